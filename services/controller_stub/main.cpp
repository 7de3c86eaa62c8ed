#include "controller_stub_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::controller::ControllerStub>(argc, argv);
}
