// Placeholder: `tactus grasp` (being written).
