// Placeholder: the grasp analysis library (being written).
#pragma once
