"""Controller: simulator-free units of the paper's Fig. 2 (numpy, pinocchio, daqp only)."""
