#pragma once
// Checks, before any work, that no product of a command is written over one of its inputs or
// over another of its products (docs/spec.md §15): an atomic rename still destroys a raw log
// if the output is named like it.

#include <string>
#include <vector>

namespace auvmag {

/// A file a command reads or writes, with the name the user knows it by ("--out", "LOG",
/// "outputs.processed").
struct NamedPath {
  std::string path;
  std::string role;
};

/// Whether the two paths name one file: the same device and inode where both exist (hard and
/// symbolic links included), else the same absolute path once "." , ".." and existing
/// symbolic links are resolved.
bool sameFile(const std::string& a, const std::string& b);

/// Throws UsageError naming both when an output is the same file as an input or as another
/// output. Empty paths (options not given) are skipped.
void requireDistinctPaths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs);

}  // namespace auvmag
