#include "ledger_node.hpp"

int main(int argc, char** argv) { return groundcell::RunService<groundcell::ledger::Ledger>(argc, argv); }
