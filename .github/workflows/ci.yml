# Runs the project's own CI entry point (the README's `make test`) on every push and pull request.
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: make test (.ci/run installs chromium and sets up .venv)
        run: sudo -E bash .ci/run
