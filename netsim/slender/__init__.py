"""Slender elements: what the tether, the net's threads and (later) the cable net share: section
formulas (EA, EI, linear density; section.py), the chain bending law (chain_bending.py) and the point
body on three slides (point_body.py)."""
