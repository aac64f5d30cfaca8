# The reference site: `make docs` serves it on 127.0.0.1 with live reload,
# `make site` builds it into site/ with --strict.
# Kept plain on purpose (theme, Markdown extensions, two plugins, two small hooks) so a
# later move to Zensical or ProperDocs stays cheap.
site_name: cubic-curves
site_description: >-
  Hermite segments, natural cubic splines, Bernstein polynomials and Bézier curves:
  every result of the lecture derived with SymPy, computed with NumPy, drawn.
site_url: ""  # relative links only: the built site works from any folder or server
docs_dir: docs
strict: true

theme:
  name: material
  font: false  # no Google Fonts: the site requests nothing from any other host
  language: en
  features:
    - navigation.sections
    - navigation.top
    - search.highlight
    - content.code.copy
  # Light or dark as the reader's system says, with a toggle in the header; site.css keeps
  # both schemes at WCAG AA contrast.
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      primary: indigo
      accent: indigo
      toggle:
        icon: material/brightness-7
        name: Switch to the dark scheme
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      primary: indigo
      accent: indigo
      toggle:
        icon: material/brightness-4
        name: Switch to the light scheme

# Notebooks are discovered by glob (docs/hooks/notebooks.py expands the patterns): 01-06
# follow the lecture, 07 onward go beyond the slides. A notebook no pattern matches is
# missing from the navigation, and the site tests fail.
nav:
  - Home: index.md
  - Lectures: notebooks/0[1-6]_*.ipynb
  - Beyond the slides:
      - notebooks/0[7-9]_*.ipynb
      - notebooks/[1-9][0-9]_*.ipynb
  - Errata: errata.md
  - Glossary: glossary.md
  - For instructors: instructors.md
  - API reference:
      - cubic_curves.numeric: api/numeric.md
      - cubic_curves.symbolic: api/symbolic.md
  - Performance: performance.md

hooks:
  - docs/hooks/notebooks.py
  - docs/hooks/performance.py
  - docs/hooks/a11y.py

exclude_docs: |
  hooks/

# `make docs` rebuilds when a notebook or the package changes, not only the pages.
watch:
  - notebooks
  - src/cubic_curves
  - benchmarks

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences

extra_javascript:
  - assets/javascripts/a11y.js
  - assets/javascripts/mathjax-config.js
  - assets/mathjax/tex-chtml.js
  # The live figures (copied from the package by docs/hooks/notebooks.py): a page without
  # one loads nothing more; a page with figures mounts them and loads JSXGraph once.
  - path: assets/figures/site.js
    type: module

extra_css:
  - assets/stylesheets/site.css

# A mapping, not a list, so that mkdocs.da.yml can change one option (INHERIT merges mappings).
plugins:
  search: {}
  mkdocs-jupyter:
    include: ["*.ipynb"]
    # Each edition has its own cache: a build evicts the entries it did not use.
    cache_dir: .cache/mkdocs-jupyter/en
    # The hook hands over notebooks it has executed and cached,
    # each live figure's output already turned into its element.
    execute: false
    allow_errors: false
    # Notebook Markdown goes through this site's Markdown extensions (arithmatex above).
    markdown_cell_processor: mkdocs
    include_requirejs: false
    mathjax_version: 3
    # Only a fallback: the page's own MathJax script (extra_javascript) is found and reused.
    custom_mathjax_url: ../../assets/mathjax/tex-chtml.js
    remove_tag_config:
      remove_input_tags:
        - hide-input
      # The first cell, setup_notebook(), chooses a backend and a language: nothing for a reader.
      remove_cell_tags:
        - remove-cell
  mkdocstrings:
    default_handler: python
    handlers:
      python:
        paths: [src]
        options:
          docstring_style: numpy
          show_source: false
          show_root_heading: false  # the page's own heading names the module
          show_root_toc_entry: false
          members_order: source
          merge_init_into_class: true
          show_signature_annotations: true
          separate_signature: true
          heading_level: 2
extra:
  generator: false  # no "Made with Material" link: the pages link to no other site
  # The language switcher: the Danish edition (mkdocs.da.yml) is built into site/da.
  alternate:
    - name: English
      link: ./
      lang: en
    - name: Dansk
      link: da/
      lang: da
