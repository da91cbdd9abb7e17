"""Physical force laws shared by both engines (pure numpy/scipy/numba, no MuJoCo): the tension-only
tendon-limit thread law, contact and friction laws."""
