# The Danish edition: `make site` builds it into site/da after the English site (site/).
# Everything not set here comes from mkdocs.yml (INHERIT: mappings are merged, lists such as
# nav and hooks replaced). Material's advice for a second language: a build of its own with
# `theme.language` (the interface and the search, lunr's Danish stemmer) and the two builds
# linked by `extra.alternate`.
INHERIT: mkdocs.yml
site_description: >-
  Hermite-segmenter, naturlige kubiske splines, Bernstein-polynomier og Bézier-kurver:
  hvert resultat fra forelæsningen udledt med SymPy, beregnet med NumPy og tegnet.
# docs-da/assets is a symbolic link to docs/assets (MathJax, the stylesheet, the MathJax
# configuration): the same files, one copy in git, at the same paths as in mkdocs.yml.
docs_dir: docs-da
site_dir: site/da

theme:
  language: da

plugins:
  mkdocs-jupyter:
    cache_dir: .cache/mkdocs-jupyter/da

# The lecture notebooks in Danish (docs/hooks/notebooks.py reads extra.notebooks); the pages
# beyond the slides and the API reference are the English edition's, one folder up.
nav:
  - Hjem: index.md
  - Forelæsninger: notebooks/0[1-6]_*.ipynb
  - Errata: errata.md
  - Ordliste: glossary.md
  - For undervisere: instructors.md
  - På engelsk:
      - Hele den engelske udgave: ../
      - cubic_curves.numeric: ../api/numeric/
      - cubic_curves.symbolic: ../api/symbolic/

# The links into the English edition above are not pages of this build; the site tests check
# that every link of both editions resolves. (MkDocs makes a nav link relative to the page and
# then prefixes the ../ again, which is wrong for a target that shares the page's folder, as
# ../notebooks/… would on the notebook pages: so the pages beyond the slides are linked from
# the home page's text.) The hooks are the English edition's: notebooks from extra.notebooks.
validation:
  nav:
    not_found: info

watch:
  - notebooks/da
  - src/cubic_curves

extra:
  notebooks: notebooks/da
  alternate:
    - name: English
      link: ../
      lang: en
    - name: Dansk
      link: ./
      lang: da
