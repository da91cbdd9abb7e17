site_name: netsim
site_description: Tether-net simulation for active space-debris removal, on MuJoCo
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
    - search.highlight
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - attr_list
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.superfences
  - pymdownx.details
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
# the equations are written in TeX ($...$); the site links no script from outside the repository, so a
# page shows them as TeX source unless docs/javascripts/ holds a renderer
# the developers' investigation notes: kept in the repository, not part of the site
exclude_docs: |
  notes/
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Getting started: getting_started.md
  - Tutorial (Python API): tutorial.md
  - User guide:
      - Configs, variants, overrides: guide/configs.md
      - Command line: guide/cli.md
      - Sweeps and clusters: guide/sweeps.md
      - Designing a capture (optimize): guide/optimize.md
  - Scenarios:
      - scenarios/index.md
      - S1 basic deployment: scenarios/s01.md
      - S2 deployment sensitivity: scenarios/s02.md
      - S3 tethered deployment: scenarios/s03.md
      - S4 capture of a cylinder: scenarios/s04.md
      - S5 tumbling Apollo-like stage: scenarios/s05.md
      - S6 capture controls: scenarios/s06.md
      - S7 the headline (Zenit-2): scenarios/s07.md
      - S8 standard closures: scenarios/s08.md
      - S9 Envisat: scenarios/s09.md
      - S10 asteroid: scenarios/s10.md
      - S11 drop test: scenarios/s11.md
      - S12 detumble: scenarios/s12.md
      - S13 tow: scenarios/s13.md
  - Models:
      - models/index.md
      - Lumped net: models/net.md
      - Bending: models/bending.md
      - Cable net: models/cable_net.md
      - Chaser, tether, winch: models/chaser_tether_winch.md
      - Contact: models/contact.md
      - Closing mechanisms: models/closing.md
      - Targets: models/targets.md
      - Capture assessment: models/capture.md
      - Orbit: models/orbit.md
      - Scenario inputs: models/scenarios.md
      - Metric definitions: models/metrics.md
  - Validation: reference/validation_summary.md
  - Verification: verification.md
  - Performance: performance.md
  - Reference:
      - Metrics: reference/metrics.md
      - Configuration keys: configuration.md
      - Sweep tables:
          - S2 grids: s2_sweep.md
          - S4 Monte-Carlo: s4_montecarlo.md
          - S5 robustness: s5_table.md
          - S6 spools: s6_table.md
          - S8/S10 closures: closing_table.md
          - Contact pairs: contact_table.md
          - Contact cost: bench_contacts.md
  - Architecture:
      - How netsim works: architecture.md
      - Extending netsim: extending.md
  - Changelog: changelog.md
