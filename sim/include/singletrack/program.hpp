// How every Singletrack program ends: exit status 0 on success, 2 on bad input ("error: FILE:
// KEY: reason" on stderr), 1 on any other failure.
#pragma once

#include <exception>
#include <iostream>

#include "singletrack/error.hpp"

namespace singletrack {

template <class Run>
int run_program(Run&& run, int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace singletrack
