#include <gtest/gtest.h>

#include "grasp/analysis.h"

TEST(GraspAnalysis, Placeholder) { GTEST_SKIP() << "being written"; }
