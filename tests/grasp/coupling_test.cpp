#include <gtest/gtest.h>

TEST(Grasp_coupling, Placeholder) { GTEST_SKIP() << "being written"; }
