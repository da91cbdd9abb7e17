"""Physical force laws shared by both engines, one place each: the tension-only tendon-limit thread
law (:mod:`netsim.laws.tendon_limit`: the physical -> solver-parameter mapping and the compiled
predictive activation), normal contact (:mod:`netsim.laws.contact`) and tangential friction
(:mod:`netsim.laws.friction`). Pure numpy/scipy/numba: no MuJoCo, no engine imports."""
