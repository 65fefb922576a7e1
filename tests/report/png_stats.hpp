#pragma once
// A small PNG reader for the report tests (8-bit RGB or RGBA, not interlaced, as Chromium
// writes screenshots): how many distinct colours a screenshot has and how much of it differs
// from its background, to tell a rendered page from a blank one.
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::test {

struct PngStats {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::size_t distinct_colours = 0;
  double non_background_fraction = 0.0;  // pixels differing from the top-left pixel
};

inline std::uint32_t png_u32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

inline PngStats png_stats(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (file.size() < 8 || !std::equal(signature, signature + 8, file.begin())) {
    throw std::runtime_error(path + ": not a PNG");
  }
  PngStats stats;
  int bit_depth = 0, colour_type = 0, interlace = 0;
  std::vector<std::uint8_t> compressed;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::uint32_t length = png_u32(&file[at]);
    const std::string type(reinterpret_cast<const char*>(&file[at + 4]), 4);
    const std::uint8_t* data = &file[at + 8];
    if (at + 12 + length > file.size()) throw std::runtime_error(path + ": truncated chunk");
    if (type == "IHDR") {
      stats.width = png_u32(data);
      stats.height = png_u32(data + 4);
      bit_depth = data[8];
      colour_type = data[9];
      interlace = data[12];
    } else if (type == "IDAT") {
      compressed.insert(compressed.end(), data, data + length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (bit_depth != 8 || (colour_type != 2 && colour_type != 6) || interlace != 0) {
    throw std::runtime_error(path + ": only 8-bit RGB/RGBA non-interlaced PNG is read here");
  }
  const std::size_t channels = colour_type == 6 ? 4 : 3;
  const std::size_t stride = stats.width * channels;
  std::vector<std::uint8_t> raw((stride + 1) * stats.height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (::uncompress(raw.data(), &raw_size, compressed.data(),
                   static_cast<uLong>(compressed.size())) != Z_OK ||
      raw_size != raw.size()) {
    throw std::runtime_error(path + ": image data does not inflate");
  }
  // Undo the per-row filters (PNG specification, section 9).
  std::vector<std::uint8_t> pixels(stride * stats.height);
  for (std::size_t y = 0; y < stats.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* src = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &pixels[y * stride];
    const std::uint8_t* up = y > 0 ? &pixels[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= channels ? row[x - channels] : 0;
      const int b = up ? up[x] : 0;
      const int c = (up && x >= channels) ? up[x - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c;
          const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default:
          throw std::runtime_error(path + ": unknown PNG row filter");
      }
      row[x] = static_cast<std::uint8_t>(src[x] + predictor);
    }
  }
  std::set<std::uint32_t> colours;
  std::size_t differing = 0;
  const std::uint32_t background =
      (std::uint32_t(pixels[0]) << 16) | (std::uint32_t(pixels[1]) << 8) | std::uint32_t(pixels[2]);
  for (std::size_t i = 0; i + channels <= pixels.size(); i += channels) {
    const std::uint32_t rgb = (std::uint32_t(pixels[i]) << 16) |
                              (std::uint32_t(pixels[i + 1]) << 8) | std::uint32_t(pixels[i + 2]);
    colours.insert(rgb);
    if (rgb != background) ++differing;
  }
  stats.distinct_colours = colours.size();
  const std::size_t total = static_cast<std::size_t>(stats.width) * stats.height;
  stats.non_background_fraction = total ? static_cast<double>(differing) / total : 0.0;
  return stats;
}

}  // namespace usv::test
