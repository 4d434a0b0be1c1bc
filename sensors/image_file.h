#pragma once
// An image file a user named (a TUM folder's frame, a stereo pair, calibration views), read so
// that whatever is wrong with it gives etasim's one line and nothing else on stderr (issue 14,
// "More than one line"): OpenCV's `[ WARN ] imread_(...)` is silenced for the call, a PNG's bytes
// are checked before the decoder sees them (libpng prints "libpng error: ..." for a corrupt one,
// sensors/png_check.h), and a decoder that throws is reported like any unreadable file.

#include <opencv2/core.hpp>
#include <string>

namespace etasim {

/// The image at `path` decoded with cv::imread `flags` (cv::IMREAD_*). Throws InputError
/// "PATH: no such file (WHAT)" or "PATH: not a readable image (WHAT)[: the PNG's problem]";
/// `what` names the image for the user, e.g. "the LEFT image".
cv::Mat ReadImageFile(const std::string& path, int flags, const std::string& what);

}  // namespace etasim
