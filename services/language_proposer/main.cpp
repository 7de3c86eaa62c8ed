#include "language_proposer_node.hpp"

int main(int argc, char** argv) {
  return groundcell::RunService<groundcell::proposer::LanguageProposer>(argc, argv);
}
