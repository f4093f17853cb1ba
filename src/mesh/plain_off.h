// src/mesh/plain_off.h -- private to the mesh module: a fast path for the commonest mesh
// file, plain ASCII OFF, beside the checked CGAL path (mesh_scan.h, then polygon_soup.h).
//
// Why a hand-written reader, when CGAL reads meshes: on a 1,000,000-face OFF file the
// structural scan (istringstream per line) and CGAL's stream reader (operator>> per number)
// took 2.7 s of a 6.3 s first image (docs/performance.md, "Time to the first image"). This
// reader parses the same files in one streaming pass with std::from_chars (correctly rounded,
// as CGAL's strtod-based operator>> is), so it yields the very doubles and indices CGAL yields.
//
// It takes only what it fully understands and declines everything else, malformed files
// included, so that every other file, and every error message, is the CGAL path's:
//   - the magic token exactly "OFF" (no COFF, NOFF, STOFF, 4OFF, nOFF, BINARY), the counts
//     on its line or the next token line, three whole integers, #V and #F positive (with
//     two, CGAL reads the first coordinate as the third);
//   - whole-line '#' comments before the counts, blank lines anywhere; no '#' after the counts;
//   - declared counts within what the file's size can hold (the scan's size-first check);
//   - each vertex line exactly three coordinates, each a whole from_chars token that is
//     finite and zero or normal (no subnormal, no '+', no hex, no nan or inf);
//   - each face line a whole corner count n >= 3 and exactly n indices in [0, #V), nothing
//     after them (no face colour);
//   - nothing but white space after the last face;
//   - lines of at most kPlainOffMaxLine bytes.
// Memory: one read buffer of kPlainOffChunk bytes, and the soup: reserved ahead for the
// declared counts up to 32 MiB an array (a count is a claim until the body backs it), grown
// beyond as the body is read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "glint/mesh/triangle_mesh.h"
#include "mesh/polygon_soup.h"

namespace glint::mesh::detail {

constexpr std::size_t kPlainOffChunk = std::size_t(1) << 20;  // bytes read at a time
constexpr std::size_t kPlainOffMaxLine = kPlainOffChunk;      // a longer line: declined

// Reads `path` (a regular file of `file_size` bytes) into *soup and returns true when it is
// plain ASCII OFF as above; returns false, with *soup cleared, when it declines the file
// (the caller then scans it and hands it to CGAL). Throws InputError only where opening or
// reading the file fails.
bool read_plain_off(const std::filesystem::path& path, std::uintmax_t file_size, PolygonSoup* soup);

// Whether the header of `path` is one read_plain_off takes (the body is not read), with its
// counts into *counts (plain_off set): the memory estimate's guess of the path a file will
// take (MeshCounts::plain_off). A header it takes passes the scan's header checks too.
bool plain_off_header(const std::filesystem::path& path, std::uintmax_t file_size,
                      MeshCounts* counts);

}  // namespace glint::mesh::detail
