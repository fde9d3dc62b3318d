// placeholder: checks of the paper schedules (in progress)
#include <gtest/gtest.h>
