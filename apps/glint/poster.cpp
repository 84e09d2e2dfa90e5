#include "poster.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include <glint/core/file.h>
#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

#include "file_names.h"
#include "frame_sequence.h"

namespace glint::cli {
namespace {

template <class Sample>
std::vector<std::uint8_t> bytes_of(const std::vector<Sample>& samples) {
  std::vector<std::uint8_t> bytes(samples.size() * sizeof(Sample));
  std::memcpy(bytes.data(), samples.data(), bytes.size());
  return bytes;
}

}  // namespace

Status set_poster_size(escape::EscapeParams& params, const std::string& size) {
  auto parsed = parse_image_size(size, escape::max_poster_side);
  if (!parsed) return with_location(parsed.error(), "size");
  if (parsed->width > escape::max_image_side)
    return make_error("a poster is at most " + std::to_string(escape::max_image_side) + " pixels wide, not " +
                          std::to_string(parsed->width),
                      "size");
  params.width = parsed->width;
  params.height = parsed->height;
  return {};
}

Status render_poster(const cluster::Session& session, const PosterJob& job) {
  const escape::EscapeParams& params = job.params;
  auto orbit = broadcast_reference_orbit(session, params);
  GLINT_TRY(session.first_failure(orbit ? Status{} : Status(orbit.error())));
  const long long default_rows =
      std::clamp(poster_band_pixels / params.width, 1LL, static_cast<long long>(escape::max_image_side));
  const int band_rows =
      static_cast<int>(std::min<long long>(job.band_rows > 0 ? job.band_rows : default_rows, params.height));
  const std::size_t bands = static_cast<std::size_t>((params.height + band_rows - 1) / band_rows);
  auto make_band = [&](std::size_t band) -> Result<std::vector<std::uint8_t>> {
    const int first = static_cast<int>(band) * band_rows;
    const int rows = std::min(band_rows, params.height - first);
    auto field = escape::render_escape_rows(params, *orbit, first, rows);
    if (!field) return field.error();
    if (job.depth == 16) {
      auto image = escape::color_field16(*field, *job.palette, job.color);
      if (!image) return image.error();
      return bytes_of(image->samples);
    }
    auto image = escape::color_field8(*field, *job.palette, job.color);
    if (!image) return image.error();
    return std::move(image->samples);
  };
  OutputSet outputs;
  Status reserved = session.is_root() ? reserve_outputs(outputs, {job.output, job.write_location}) : Status{};
  int shown = -1;
  std::size_t taken = 0;
  return cluster::stream_in_order(session, bands, make_band, [&](const cluster::NextItem& next) -> Status {
    GLINT_TRY(reserved);
    // The PNG pulls its rows a band at a time: each band is the stream's next item.
    GLINT_TRY(write_png_streamed(job.output, params.width, params.height, 3, job.depth,
                                 [&](int) -> Result<std::vector<std::uint8_t>> {
                                   auto band = next();
                                   const int percent = static_cast<int>(100 * ++taken / bands);
                                   if (job.progress && percent != shown) {
                                     std::fprintf(stderr, "\rposter %3d%% ", percent);
                                     shown = percent;
                                   }
                                   return band;
                                 }));
    if (job.progress) std::fputc('\n', stderr);
    if (!job.write_location.empty())
      GLINT_TRY(escape::write_location(job.write_location, escape::Location{params.view, params.max_iterations}));
    return outputs.commit();
  });
}

}  // namespace glint::cli
