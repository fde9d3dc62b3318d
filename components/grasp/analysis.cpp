#include "grasp/analysis.h"
