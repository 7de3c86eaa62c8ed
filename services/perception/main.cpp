#include "perception_node.hpp"

int main(int argc, char** argv) { return groundcell::RunService<groundcell::perception::PerceptionService>(argc, argv); }
