// Placeholder: grasp benchmarks (being written).
