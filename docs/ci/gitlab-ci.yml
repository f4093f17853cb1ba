# glint port check, sharded over N runners, on GitLab CI (docs/ci/README.md).
# Copy to .gitlab-ci.yml of the repository that holds glint, replace the candidate line with
# your port's renders, and set N ("parallel"; the jobs read it as CI_NODE_TOTAL).
#   glint   builds the Debian package, or downloads a released one (CI/CD variable
#           GLINT_DEB_URL)
#   check   N jobs (parallel: N; CI_NODE_INDEX = K): glint port check --shard K/N, its report
#           part and JUnit kept as artifacts (the JUnit also as GitLab's test report)
#   merge   glint report merge of every part (GitLab unpacks the N jobs' artifacts into one
#           folder: the parts are named report-K-of-N.json, so none overwrites another):
#           exit 1, and the pipeline red, when a part is missing or a scene failed
# tests/ci/run_ci.py runs these jobs in order on one machine (ctest "ci: ...").
stages: [build, check, merge]

default:
  image: debian:12

glint:
  stage: build
  script:
    - mkdir -p dist
    - |
      if [ -n "${GLINT_DEB_URL:-}" ]; then
        curl -fsSL -o dist/glint.deb "$GLINT_DEB_URL"
      else
        tools/setup.sh --packages-only
        cmake --preset release
        cmake --build --preset release
        (cd build && cpack -G DEB -B ../dist)
        mv dist/glint_*.deb dist/glint.deb
      fi
  artifacts:
    paths: [dist/glint.deb]

check:
  stage: check
  needs: [glint]
  parallel: 3
  script:
    - export PATH="$(docs/ci/install-glint.sh dist/glint.deb "$CI_PROJECT_DIR/.glint"):$PATH"
    - docs/ci/candidate.sh . candidate "$CI_NODE_INDEX/$CI_NODE_TOTAL"
    - glint port check --candidate candidate --golden golden --shard "$CI_NODE_INDEX/$CI_NODE_TOTAL" --report report --junit "junit/port-$CI_NODE_INDEX.xml"
  artifacts:
    when: always
    paths: [report/, junit/]
    reports:
      junit: junit/port-*.xml

merge:
  stage: merge
  needs: [glint, check]
  when: always
  script:
    - export PATH="$(docs/ci/install-glint.sh dist/glint.deb "$CI_PROJECT_DIR/.glint"):$PATH"
    - glint report merge report -o merged
  artifacts:
    when: always
    paths: [merged/]
