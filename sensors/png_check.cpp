#include "sensors/png_check.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace etasim {
namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);

uint32_t Be32(std::string_view b, size_t at) {
  return uint32_t(uint8_t(b[at])) << 24 | uint32_t(uint8_t(b[at + 1])) << 16 |
         uint32_t(uint8_t(b[at + 2])) << 8 | uint32_t(uint8_t(b[at + 3]));
}

// Printable chunk types as they are, anything else as hex (a garbage file's "type").
std::string TypeName(std::string_view t) {
  for (char c : t)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) {
      static const char* hex = "0123456789abcdef";
      std::string s = "0x";
      for (char h : t) s += hex[uint8_t(h) >> 4], s += hex[uint8_t(h) & 15];
      return s;
    }
  return std::string(t);
}

// The rows of the filtered image data: `rows` rows of `stride` bytes (filter byte included),
// one segment per Adam7 pass when interlaced (PNG spec section 8.2).
struct RowRun {
  uint64_t rows, stride;
};

std::vector<RowRun> Rows(uint64_t w, uint64_t h, uint64_t bits_per_pixel, bool interlaced) {
  auto stride = [&](uint64_t width) { return 1 + (width * bits_per_pixel + 7) / 8; };
  if (!interlaced) return {{h, stride(w)}};
  static constexpr std::array<std::array<uint64_t, 4>, 7> kAdam7 = {{{0, 0, 8, 8},
                                                                     {4, 0, 8, 8},
                                                                     {0, 4, 4, 8},
                                                                     {2, 0, 4, 4},
                                                                     {0, 2, 2, 4},
                                                                     {1, 0, 2, 2},
                                                                     {0, 1, 1, 2}}};
  std::vector<RowRun> runs;
  for (const auto& [x0, y0, dx, dy] : kAdam7) {
    const uint64_t pw = w > x0 ? (w - x0 + dx - 1) / dx : 0,
                   ph = h > y0 ? (h - y0 + dy - 1) / dy : 0;
    if (pw > 0 && ph > 0) runs.push_back({ph, stride(pw)});
  }
  return runs;
}

// Inflates the IDAT stream in pieces and checks it against the rows, without holding the
// image: exactly as many bytes as the rows need, each row's filter byte 0..4.
std::string CheckImageData(const std::vector<std::string_view>& idat,
                           const std::vector<RowRun>& runs) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return "zlib could not start";
  std::array<unsigned char, 1 << 16> out;
  size_t run = 0;
  uint64_t row = 0, at_in_row = 0;  // position in the row structure
  std::string problem;
  int rc = Z_OK;
  for (size_t k = 0; k < idat.size() && rc != Z_STREAM_END && problem.empty(); ++k) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(idat[k].data()));
    z.avail_in = uInt(idat[k].size());
    // On while input is left, or while the last call filled the buffer (output still pending).
    do {
      z.next_out = out.data();
      z.avail_out = uInt(out.size());
      rc = inflate(&z, Z_NO_FLUSH);
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
        problem = std::string("IDAT data is not a valid zlib stream (") +
                  (z.msg ? z.msg : "zlib error") + ")";
        break;
      }
      const size_t n = out.size() - z.avail_out;
      for (size_t i = 0; i < n;) {
        if (run == runs.size()) {
          problem = "IDAT data holds more than IHDR's image";
          break;
        }
        if (at_in_row == 0 && out[i] > 4) {
          problem = "row " + std::to_string(row) + " has filter type " + std::to_string(out[i]) +
                    " (allowed: 0-4)";
          break;
        }
        const uint64_t take = std::min<uint64_t>(runs[run].stride - at_in_row, n - i);
        i += size_t(take), at_in_row += take;
        if (at_in_row == runs[run].stride) {
          at_in_row = 0;
          if (++row == runs[run].rows) row = 0, ++run;
        }
      }
      if (rc == Z_BUF_ERROR && n == 0) break;  // needs the next chunk's bytes
    } while ((z.avail_in > 0 || z.avail_out == 0) && rc != Z_STREAM_END && problem.empty());
  }
  inflateEnd(&z);
  if (!problem.empty()) return problem;
  if (rc != Z_STREAM_END) return "IDAT data ends before its zlib stream does";
  if (run != runs.size()) return "IDAT data ends before the image's last row";
  return "";
}

}  // namespace

bool HasPngSignature(std::string_view b) {
  return b.substr(0, kSignature.size()) == kSignature;
}

std::string PngProblem(std::string_view b) {
  if (!HasPngSignature(b)) return "no PNG signature";
  size_t at = kSignature.size();
  uint32_t width = 0, height = 0;
  int colour = -1, depth = 0;
  bool interlaced = false, have_plte = false, idat_done = false;
  std::vector<std::string_view> idat;
  for (int index = 0;; ++index) {
    if (b.size() - at < 12)
      return "truncated: " + std::to_string(b.size() - at) + " bytes at byte " +
             std::to_string(at) + " where a chunk" + (index == 0 ? " (IHDR)" : " or IEND") +
             " should start";
    const uint32_t len = Be32(b, at);
    const std::string_view type = b.substr(at + 4, 4);
    const std::string name = TypeName(type);
    // A file that is not chunks at all says so before its "chunk" is measured.
    if (index == 0 && (type != "IHDR" || len != 13))
      return "the first chunk is " + name + ", not a 13-byte IHDR";
    if (len > 0x7fffffffu)
      return "chunk " + name + " at byte " + std::to_string(at) + " has length " +
             std::to_string(len);
    if (b.size() - at - 12 < len)
      return "truncated: chunk " + name + " at byte " + std::to_string(at) + " needs " +
             std::to_string(len + 12) + " bytes, " + std::to_string(b.size() - at) + " left";
    const std::string_view data = b.substr(at + 8, len);
    const uint32_t crc = uint32_t(
        crc32(crc32(0, Z_NULL, 0), reinterpret_cast<const Bytef*>(b.data() + at + 4), len + 4));
    if (crc != Be32(b, at + 8 + len))
      return "chunk " + name + " at byte " + std::to_string(at) + " has a wrong CRC";
    const std::string where = " at byte " + std::to_string(at);
    at += 12 + size_t(len);
    if (index == 0) {
      width = Be32(data, 0), height = Be32(data, 4), depth = uint8_t(data[8]),
      colour = uint8_t(data[9]);
      const auto bits_ok = [&](std::initializer_list<int> ok) {
        for (int d : ok)
          if (d == depth) return true;
        return false;
      };
      const bool ok = (colour == 0 && bits_ok({1, 2, 4, 8, 16})) ||
                      (colour == 3 && bits_ok({1, 2, 4, 8})) ||
                      ((colour == 2 || colour == 4 || colour == 6) && bits_ok({8, 16}));
      if (width == 0 || height == 0 || width > 0x7fffffffu || height > 0x7fffffffu)
        return "IHDR gives " + std::to_string(width) + "x" + std::to_string(height) + " pixels";
      if (!ok)
        return "IHDR gives colour type " + std::to_string(colour) + " with bit depth " +
               std::to_string(depth);
      if (data[10] != 0 || data[11] != 0 || uint8_t(data[12]) > 1)
        return "IHDR gives an unknown compression, filter or interlace method";
      interlaced = data[12] == 1;
      continue;
    }
    if (type == "IHDR") return "a second IHDR" + where;
    if (type == "PLTE") {
      if (!idat.empty()) return "PLTE after IDAT" + where;
      if (len == 0 || len % 3 != 0 || len / 3 > 256)
        return "PLTE" + where + " of " + std::to_string(len) + " bytes";
      have_plte = true;
    } else if (type == "IDAT") {
      if (idat_done) return "IDAT chunks not in one run" + where;
      if (colour == 3 && !have_plte)
        return "IDAT" + where + " before the palette colour type 3 needs";
      idat.push_back(data);
    } else if (type == "IEND") {
      if (idat.empty()) return "IEND" + where + " without image data (IDAT)";
      break;
    } else {
      if (type[0] >= 'A' && type[0] <= 'Z') return "unknown critical chunk " + name + where;
      if (!idat.empty()) idat_done = true;
    }
  }
  static constexpr int kChannels[7] = {1, 0, 3, 1, 2, 0, 4};
  return CheckImageData(
      idat, Rows(width, height, uint64_t(kChannels[colour]) * uint64_t(depth), interlaced));
}

}  // namespace etasim
