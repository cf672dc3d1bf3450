# The documentation site: mkdocs build --strict (offline; tests/test_docs.py builds it).
# pip install -e ".[docs]" brings what it needs.
site_name: hexadyn
site_description: Dynamic force analysis of 6-DOF parallel manipulators (Stewart-Gough platforms)
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false

theme:
  name: material
  font: false          # no web fonts: the site reads offline
  features:
    - navigation.sections
    - content.code.copy

nav:
  - Home: index.md
  - Tutorial: tutorial.ipynb
  - Guides:
      - Conventions: conventions.md
      - Theory: theory.md
      - Design support: design.md
      - Simulation and control: simulation.md
      - Stiffness and modes: stiffness.md
      - Command line: cli.md
      - Config files: config.md
      - HTML report: report.md
  - API reference:
      - hexadyn: api/hexadyn.md
      - hexadyn.design: api/design.md
      - hexadyn.presets: api/presets.md

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true

plugins:
  - search
  - mkdocs-jupyter:
      execute: true
      cache: false     # run the notebook at every build: the tutorial is tested, never stale
      allow_errors: false
      include_source: true
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: false

validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
