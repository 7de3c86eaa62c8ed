#include "watchdog_node.hpp"

int main(int argc, char** argv) { return groundcell::RunService<groundcell::watchdog::Watchdog>(argc, argv); }
