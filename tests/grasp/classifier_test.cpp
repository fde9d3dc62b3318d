#include <gtest/gtest.h>

TEST(Grasp_classifier, Placeholder) { GTEST_SKIP() << "being written"; }
