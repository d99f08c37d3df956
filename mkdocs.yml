site_name: flexmbd
site_description: Planar flexible multibody dynamics with ANCF beams — motion, dynamic stress and fatigue from one simulation
docs_dir: docs
exclude_docs: |
  gen/
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

plugins:
  - search
  - gen-files:
      scripts:
        - docs/gen/model_file_reference.py
        - docs/gen/cli_reference.py
        - docs/gen/gallery.py
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            show_symbol_type_heading: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            inherited_members: true
            merge_init_into_class: true
            heading_level: 2

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Using flexmbd:
      - Model files and the command: model_files.md
      - Report: report.md
      - Parameter studies: studies.md
      - Overhead contact lines: catenary.md
  - Examples: gallery.md
  - Theory:
      - Engine: engine.md
      - Stress: stress.md
      - Fatigue: fatigue.md
  - Validation:
      - Accuracy and speed: validation.md
      - Reliability: reliability.md
  - Reference:
      - Model file: reference/model-file.md
      - Command line: reference/cli.md
      - Python API:
          - Model: api/model.md
          - Options: api/options.md
          - Markers, sections and materials: api/items.md
          - Time functions: api/time-functions.md
          - Results: api/results.md
          - Stress: api/stress.md
          - Fatigue: api/fatigue.md
          - Overhead lines: api/passage.md
          - Tables: api/tables.md
          - Results files: api/results-file.md
          - Errors: api/errors.md
