# The docs site: `mkdocs serve` (http://127.0.0.1:8000/, live reload) or `mkdocs build --strict`
# (into site/; the test suite runs it, tests/project/test_docs.py, so a broken link, anchor or page fails).
site_name: askhelp
site_description: Point-goal navigation that learns when to ask a human for help.
docs_dir: docs
site_dir: site
strict: true
# The generators and the pictures' script are code, not pages.
exclude_docs: |
  *.py
theme:
  name: material
  font: false  # the system's fonts: nothing is fetched from outside when the site is read
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
hooks:
  - docs/reference.py
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Install and first run: install.md
  - Guides:
      - The operator console: console.md
      - Study sessions and reports: studies.md
      - Headless runs: running.md
      - Sweeps on a Ray cluster: ray.md
      - Docker: docker.md
      - Examples: examples.md
  - Reference:
      - Command line: cli.md
      - HTTP API: api.md
      - File formats: formats.md
      - CSV columns: columns.md
      - Metrics: metrics.md
      - The splits: splits.md
  - Results:
      - Overview: results.md
      - The navigation policy: nav-policy.md
      - The interaction policy and Table I: table1.md
      - Takeovers and Table II: table2.md
      - The fleet simulation: fleet.md
      - The counterfactual gate and Table III: counterfactual.md
      - A success target kept online: adaptive.md
      - "Learning from the help it gets: the experiment log": experiment-log.md
      - Performance: performance.md
  - Architecture: architecture.md
