// Test helper: the message of the InputError a call throws, "" when it throws none.
#pragma once

#include <string>

#include "core/error.h"

namespace pv_test {

template <typename F>
std::string input_error(F f) {
  try {
    f();
  } catch (const pv::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pv_test
