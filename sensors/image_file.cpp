#include "sensors/image_file.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "scenes/input_error.h"
#include "sensors/png_check.h"

namespace etasim {

cv::Mat ReadImageFile(const std::string& path, int flags, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    ThrowInputError(path, 0, "", "no such file (" + what + ")");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string problem = HasPngSignature(bytes) ? PngProblem(bytes) : "";
  // imdecode takes an int length; a file over 2 GiB is no image a user means.
  const bool decodable =
      in && problem.empty() && !bytes.empty() && bytes.size() < size_t(INT32_MAX);
  cv::Mat img;
  if (decodable) {
    const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    try {
      img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())),
                         flags);
    } catch (const cv::Exception&) {
      img.release();  // some decoders throw on a corrupt file: reported below like any other
    }
    cv::utils::logging::setLogLevel(level);
  }
  if (img.empty())
    ThrowInputError(
        path, 0, "",
        "not a readable image (" + what + ")" + (problem.empty() ? "" : ": " + problem));
  return img;
}

}  // namespace etasim
