#include "grounding_gate_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::grounding::GroundingGate>(argc, argv);
}
