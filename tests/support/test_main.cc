// Shared GoogleTest main: fixes the random seed (AG_TEST_SEED overrides it) and prints it, so a
// failing randomised test can be rerun exactly.
#include <cstdlib>
#include <iostream>

#include <gtest/gtest.h>

#include "core/util/allocator.h"
#include "tests/support/test_util.h"

namespace ag::testing {
unsigned Seed() {
  static const unsigned seed = [] {
    const char* env = std::getenv("AG_TEST_SEED");
    return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20261212u;
  }();
  return seed;
}
}  // namespace ag::testing

int main(int argc, char** argv) {
  ag::ConfigureAllocatorForImages();  // as the applications do
  ::testing::InitGoogleTest(&argc, argv);
  std::cout << "AG_TEST_SEED=" << ag::testing::Seed() << std::endl;
  std::srand(ag::testing::Seed());
  return RUN_ALL_TESTS();
}
