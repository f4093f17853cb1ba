// glint/golden/run_identity.h -- what makes two report parts parts of one run.
//
// `glint golden check` and `glint port check` shard a run over machines or jobs; `glint
// report merge` must join the N parts of ONE run, each once, and nothing else. Each part
// carries its run's identity (golden_report.h: "run"):
//   commit           of the git checkout holding the golden folder ("unknown" outside one)
//   golden_digest    "sha256:<hex>" of the golden folder's every regular file (below)
//   manifest_digest  "sha256:<hex>" of the manifest's bytes ("none" when there is none)
//   candidate        what was judged, as given: port check's --candidate folder, golden
//                    check's --scenes folder
//   selection        the scenes the run selected before sharding (--only), in name order
// Two parts merge only when every field is the same and their shard counts agree.
//
// The tree digest is SHA-256 (libmd) over, for every regular file below the folder (links
// followed) in byte order of its relative path, the line "<path>\0<size>\0<sha256 of the
// file>\n"; temporaries a killed run left (core/atomic_file.h) are not part of the tree.
// Files are read through the one regular-file open (core/input_file.h), streaming.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace glint::golden {

struct RunIdentity {
  std::string commit;
  std::string golden_digest;
  std::string manifest_digest;
  std::string candidate;
  std::vector<std::string> selection;

  bool operator==(const RunIdentity&) const = default;
};

// "sha256:" and 64 lowercase hex digits.
std::string sha256_of_bytes(const std::string& bytes);
std::string sha256_of_file(const std::filesystem::path& path);
std::string sha256_of_tree(const std::filesystem::path& dir);

// Whether `digest` has the form above.
bool is_sha256_digest(const std::string& digest);

}  // namespace glint::golden
