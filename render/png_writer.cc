#include "render/png_writer.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace tooluse::render {

namespace {

// Everything the setjmp function touches: plain data only, so a longjmp out
// of libpng skips no destructor.
struct EncodeJob {
  std::ostream* out;
  const png_bytep* rows;  // top to bottom
  png_uint_32 width;
  png_uint_32 height;
  int compression_level;
  bool filter;
  const char* software;  // null: no text chunk
  char error[256];
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* job = static_cast<EncodeJob*>(png_get_error_ptr(png));
  std::snprintf(job->error, sizeof job->error, "%s", message);
  // Not returning: libpng's default handler would print to stderr first.
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // nothing a user could act on

void on_write(png_structp png, png_bytep data, png_size_t size) {
  auto* job = static_cast<EncodeJob*>(png_get_io_ptr(png));
  job->out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!*job->out) png_error(png, "cannot write the PNG data (disk full?)");
}

void on_flush(png_structp png) {
  auto* job = static_cast<EncodeJob*>(png_get_io_ptr(png));
  job->out->flush();
}

// The only function that calls setjmp. Locals that are modified after it
// and read after a longjmp would be indeterminate; there are none.
bool encode(EncodeJob* job) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job, on_error, on_warning);
  if (!png) {
    std::snprintf(job->error, sizeof job->error, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(job->error, sizeof job->error, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, job, on_write, on_flush);
  png_set_IHDR(png, info, job->width, job->height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, job->compression_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, job->filter ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_text text = {};
  if (job->software) {
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = const_cast<png_charp>("Software");
    text.text = const_cast<png_charp>(job->software);
    text.text_length = std::strlen(job->software);
    png_set_text(png, info, &text, 1);  // written by png_write_info, before IDAT
  }
  png_write_info(png, info);
  // After the header (libpng checks it): drop the 4th byte of each pixel.
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, const_cast<png_bytepp>(job->rows));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const Image& image, std::ostream& out, const std::string& name,
               const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw core::InputError("cannot write '" + name + "': the image is empty or malformed");
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw core::InputError("PNG compression level must be 0..9");
  }
  // The flip happens here, once: row pointers in top-to-bottom order.
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.row(y));
  EncodeJob job{&out,
                rows.data(),
                static_cast<png_uint_32>(image.width),
                static_cast<png_uint_32>(image.height),
                options.compression_level,
                options.filter,
                options.software.empty() ? nullptr : options.software.c_str(),
                {}};
  if (!encode(&job)) throw core::InputError("cannot write '" + name + "': " + job.error);
}

void save_png(const Image& image, const std::filesystem::path& path, const PngOptions& options) {
  core::AtomicFile file(path);
  write_png(image, file.stream(), path.string(), options);
  file.commit();
}

}  // namespace tooluse::render
