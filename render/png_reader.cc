#include "render/png_reader.h"

#include <png.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace tooluse::render {

namespace {

// The state shared by the two setjmp functions: plain data only.
struct DecodeJob {
  std::FILE* file;
  png_structp png;
  png_infop info;
  png_uint_32 width;
  png_uint_32 height;
  char error[256];
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* job = static_cast<DecodeJob*>(png_get_error_ptr(png));
  std::snprintf(job->error, sizeof job->error, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Reads the header and sets the transformations to 8-bit RGBA.
bool read_header(DecodeJob* job) {
  if (setjmp(png_jmpbuf(job->png))) return false;
  png_init_io(job->png, job->file);
  png_read_info(job->png, job->info);
  png_set_expand(job->png);  // palette and low-bit grey to 8 bits, tRNS to alpha
  png_set_strip_16(job->png);
  png_set_gray_to_rgb(job->png);
  png_set_filler(job->png, 0xff, PNG_FILLER_AFTER);  // RGB -> RGBA; no change if alpha is there
  png_set_interlace_handling(job->png);
  png_read_update_info(job->png, job->info);
  job->width = png_get_image_width(job->png, job->info);
  job->height = png_get_image_height(job->png, job->info);
  if (png_get_rowbytes(job->png, job->info) != static_cast<png_size_t>(job->width) * 4) {
    std::snprintf(job->error, sizeof job->error, "unexpected row layout after conversion");
    return false;
  }
  return true;
}

bool read_rows(DecodeJob* job, png_bytepp rows) {
  if (setjmp(png_jmpbuf(job->png))) return false;
  png_read_image(job->png, rows);
  png_read_end(job->png, nullptr);
  return true;
}

}  // namespace

Image read_png(const std::filesystem::path& path) {
  const std::string name = path.string();
  DecodeJob job{std::fopen(name.c_str(), "rb"), nullptr, nullptr, 0, 0, {}};
  if (!job.file) throw core::InputError("cannot read '" + name + "'");
  job.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, on_error, on_warning);
  if (job.png) job.info = png_create_info_struct(job.png);
  Image image;
  bool ok = job.png && job.info && read_header(&job);
  if (ok) {
    image.width = static_cast<int>(job.width);
    image.height = static_cast<int>(job.height);
    image.rgba.resize(static_cast<std::size_t>(job.width) * job.height * 4);
    std::vector<png_bytep> rows(job.height);
    for (png_uint_32 y = 0; y < job.height; ++y) {
      rows[y] = image.rgba.data() + static_cast<std::size_t>(y) * job.width * 4;
    }
    ok = read_rows(&job, rows.data());
  }
  png_destroy_read_struct(job.png ? &job.png : nullptr, job.info ? &job.info : nullptr, nullptr);
  std::fclose(job.file);
  if (!ok) {
    throw core::InputError("cannot read '" + name +
                           "' as PNG: " + (job.error[0] ? job.error : "out of memory"));
  }
  return image;
}

std::string png_software(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8];
  static const char kSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (!in.read(signature, 8) || std::memcmp(signature, kSignature, 8) != 0) return "";
  // Chunks: length (4 bytes, big-endian), type (4), data, CRC (4).
  for (int chunk = 0; chunk < 64; ++chunk) {
    unsigned char head[8];
    if (!in.read(reinterpret_cast<char*>(head), 8)) return "";
    const std::uint32_t length = (std::uint32_t(head[0]) << 24) | (std::uint32_t(head[1]) << 16) |
                                 (std::uint32_t(head[2]) << 8) | std::uint32_t(head[3]);
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (type == "IDAT" || type == "IEND") return "";
    if (type == "tEXt" && length < 4096) {
      std::string data(length, '\0');
      if (!in.read(data.data(), length)) return "";
      const std::string key = "Software";
      if (data.size() > key.size() && data.compare(0, key.size(), key) == 0 &&
          data[key.size()] == '\0') {
        return data.substr(key.size() + 1);
      }
      in.seekg(4, std::ios::cur);  // the CRC
    } else {
      in.seekg(std::streamoff(length) + 4, std::ios::cur);
    }
    if (!in) return "";
  }
  return "";
}

}  // namespace tooluse::render
