#include "schema_gate_node.hpp"

int main(int argc, char** argv) { return groundcell::RunService<groundcell::schema::SchemaGate>(argc, argv); }
