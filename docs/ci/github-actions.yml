# glint port check, sharded over N runners, on GitHub Actions (docs/ci/README.md).
# Copy to .github/workflows/ of the repository that holds glint (or your port with glint as a
# checkout), replace the "Render the candidate" step with your port's renders, and set N in
# two places: the matrix's shard list and SHARDS.
#   glint   builds the Debian package, or downloads a released one (variable GLINT_DEB_URL)
#   check   N jobs, one per shard (matrix.shard = K): glint port check --shard K/N, its report
#           part (report-K-of-N.json and the scenes' images) and JUnit uploaded
#   merge   glint report merge of every part: exit 1, and the workflow red, when a part is
#           missing, repeated or of another run, or a scene failed
# tests/ci/run_ci.py runs these jobs in order on one machine (ctest "ci: ...").
name: glint port check
on: [push, pull_request]
env:
  SHARDS: 3
jobs:
  glint:
    runs-on: ubuntu-latest
    container: debian:12
    env:
      GLINT_DEB_URL: ${{ vars.GLINT_DEB_URL }}
    steps:
      - uses: actions/checkout@v4
      - name: Build the glint package, or take a released one
        shell: bash
        run: |
          mkdir -p dist
          if [ -n "${GLINT_DEB_URL:-}" ]; then
            curl -fsSL -o dist/glint.deb "$GLINT_DEB_URL"
          else
            tools/setup.sh --packages-only
            cmake --preset release
            cmake --build --preset release
            (cd build && cpack -G DEB -B ../dist)
            mv dist/glint_*.deb dist/glint.deb
          fi
      - uses: actions/upload-artifact@v4
        with:
          name: glint-deb
          path: dist/glint.deb

  check:
    needs: glint
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          name: glint-deb
          path: dist
      - name: Install glint
        shell: bash
        run: docs/ci/install-glint.sh dist/glint.deb "$RUNNER_TEMP/glint" >> "$GITHUB_PATH"
      - name: Render the candidate (your port's renders go here)
        shell: bash
        run: docs/ci/candidate.sh . candidate "${{ matrix.shard }}/$SHARDS"
      - name: glint port check, shard ${{ matrix.shard }}
        shell: bash
        run: >
          glint port check --candidate candidate --golden golden
          --shard "${{ matrix.shard }}/$SHARDS" --report report
          --junit "junit/port-${{ matrix.shard }}.xml"
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: report-part-${{ matrix.shard }}
          path: |
            report/
            junit/

  merge:
    needs: check
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          name: glint-deb
          path: dist
      - name: Install glint
        shell: bash
        run: docs/ci/install-glint.sh dist/glint.deb "$RUNNER_TEMP/glint" >> "$GITHUB_PATH"
      - uses: actions/download-artifact@v4
        with:
          pattern: report-part-*
          path: parts
      - name: glint report merge
        shell: bash
        run: glint report merge parts/report-part-*/report -o merged
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: report
          path: merged/
