#include "approval_gate_node.hpp"

int main(int argc, char** argv) { return groundcell::RunService<groundcell::approval::ApprovalGate>(argc, argv); }
