#include "core/process_exit.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace pv {

void exit_without_teardown(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);  // every open C stream
  std::_Exit(code);
}

}  // namespace pv
