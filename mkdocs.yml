# python -m mkdocs build --strict (tests/test_docs.py builds it in the test suite)
site_name: sb3_vic
site_description: Variable impedance control for Stable-Baselines3
docs_dir: docs
site_dir: site
strict: true
# broken anchors fail the strict build too (MkDocs reports them at INFO by default)
validation:
  anchors: warn
theme:
  name: material
  features: [navigation.sections, content.code.copy]
hooks:
  - docs/_hooks.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
nav:
  - Getting started: index.md
  - Concepts: concepts.md
  - Robots and tasks: robots.md
  - Task space: TASK_SPACE.md
  - Training: training.md
  - Evaluating and TensorBoard: evaluating.md
  - Export and actuators: export.md
  - Studies: studies.md
  - Adding a robot: adding_a_robot.md
  - Results: results.md
  - Reproduction: REPRODUCTION.md
  - Verdicts: verdicts.md
  - Benchmarks:
      - Performance: performance.md
      - Measurements: BENCHMARKS.md
  - Design notes:
      - Decisions: design.md
      - The arm task: ARM_TASK.md
      - Target maps: TARGET_MAPS.md
  - API reference: api.md
  - Contributing: contributing.md
  - Changelog: changelog.md
