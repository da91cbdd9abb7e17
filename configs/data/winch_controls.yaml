# The named winch controls of docs/models/chaser_tether_winch.md#chaser (config key winch.control), read by netsim.config.
# Deployment controls D1-D6 start free spooling and switch at t_w (winch.switch_time, written "t_w");
# the capture controls C1-C6 are free except in a window at absolute times [s]. Rates in m/s (> 0 pays out).
D1: [{start: 0, mode: free}]
D2: [{start: 0, mode: free}, {start: t_w, mode: locked}]
D3: [{start: 0, mode: free}, {start: t_w, mode: rate, rate: -1.5}]
D4: [{start: 0, mode: free}, {start: t_w, mode: rate, rate: 2.0}]
D5: [{start: 0, mode: free}, {start: t_w, mode: rate, rate: 4.0}]
D6: [{start: 0, mode: rate, rate: 2.0}]
C1: [{start: 0, mode: free}]
C2: [{start: 0, mode: free}, {start: 18.0, mode: rate, rate: -2.0}, {start: 19.0, mode: free}]
C3: [{start: 0, mode: free}, {start: 29.0, mode: rate, rate: -2.0}, {start: 31.0, mode: free}]
C4: [{start: 0, mode: free}, {start: 24.0, mode: rate, rate: -1.0}, {start: 32.0, mode: free}]
C5: [{start: 0, mode: free}, {start: 17.0, mode: rate, rate: 0.5}, {start: 30.0, mode: free}]
C6: [{start: 0, mode: free}, {start: 18.0, mode: rate, rate: -2.0}, {start: 19.0, mode: rate, rate: 0.5},
     {start: 30.0, mode: free}]
