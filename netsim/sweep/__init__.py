"""Parameter sweeps and Monte-Carlo studies (``netsim sweep``): sweep files and their expansion
(:mod:`netsim.sweep.expand`, pure), and running them resumably on any executor (:mod:`netsim.sweep.run`)."""
