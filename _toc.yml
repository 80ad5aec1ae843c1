format: jb-book
root: book/intro
parts:
  - caption: "R1 — Definition of tethered balloon systems (Goodyear, 1971)"
    numbered: true
    chapters:
      - file: book/r1/s1_introduction
  - caption: "Results"
    chapters:
      - file: book/scorecard
      - file: book/errata
      - file: book/references
