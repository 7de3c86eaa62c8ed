#include "geometry_gate_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::geometry::GeometryGate>(argc, argv);
}
