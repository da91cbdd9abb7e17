"""Physical force laws shared by both engines: normal contact (:mod:`netsim.laws.contact`) and
tangential friction (:mod:`netsim.laws.friction`); pure numpy/scipy, no MuJoCo, no engine imports."""
