// ctest bench:peers-check: the peers model the same chain as ours (peer_check.hpp). Exit 1 if not.
#include <exception>
#include <iostream>

#include "peer_check.hpp"

int main() {
  try {
    return kanegen::bench::check_all_chains(std::cout) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "peers-check: " << e.what() << "\n";
    return 1;
  }
}
