#pragma once
// PNG encoding through libpng. Speed first (docs/architecture.md §4): zlib level 1 and
// no row filter encode an 800x800 frame in ~3 ms, against ~16 ms at the
// default level; the scene's large flat areas compress well either way.
#include <filesystem>
#include <ostream>
#include <string>

#include "render/image.h"

namespace tooluse::render {

struct PngOptions {
  int compression_level = 1;  // zlib 0..9
  bool filter = false;        // false: no row filter (fastest); true: libpng's adaptive choice
  // Not empty: written as the file's "Software" text chunk, before the image
  // data (`tooluse render` names itself there: png_software reads it back).
  std::string software;
};

// Encodes `image` onto `out` as 8-bit RGB (the alpha bytes are dropped). libpng's errors (reported
// by longjmp) are caught at the C boundary and thrown as core::InputError naming `name`.
void write_png(const Image& image, std::ostream& out, const std::string& name,
               const PngOptions& options = {});

// Writes `image` to `path` atomically (a temporary, renamed into place):
// on any error the temporary is removed and `path` is untouched.
void save_png(const Image& image, const std::filesystem::path& path,
              const PngOptions& options = {});

}  // namespace tooluse::render
