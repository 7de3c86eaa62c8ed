#include "freshness_gate_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::freshness::FreshnessGate>(argc, argv);
}
