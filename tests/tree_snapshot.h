#pragma once
// Test helper: a folder tree as {relative path: what is there}, to check
// that a refused command left every file, folder and link as it was, byte
// for byte, and no temporary beside them.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace tooluse::test_tree {

// Every entry under `root`: "file:" and a file's bytes, "folder", "link:"
// and a symbolic link's target (not followed), "other" (a FIFO, a device).
inline std::map<std::string, std::string> tree_snapshot(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> tree;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = fs::relative(e.path(), root).string();
    if (e.is_symlink()) {
      tree[rel] = "link:" + fs::read_symlink(e.path()).string();
    } else if (e.is_directory()) {
      tree[rel] = "folder";
    } else if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      tree[rel] = "file:" + bytes.str();
    } else {
      tree[rel] = "other";
    }
  }
  return tree;
}

}  // namespace tooluse::test_tree
