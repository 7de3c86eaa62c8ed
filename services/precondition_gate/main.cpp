#include "precondition_gate_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::precondition::PreconditionGate>(argc, argv);
}
