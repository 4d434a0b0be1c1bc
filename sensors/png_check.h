#pragma once
// A structural check of PNG bytes before OpenCV decodes them. OpenCV's PNG decoder keeps
// libpng's default error handler, which prints "libpng error: ..." to stderr before imread
// returns an empty image; a corrupt or truncated PNG in a user's folder must give etasim's
// one line instead (issue 14, "More than one line"). So the bytes are checked first the way
// libpng would refuse them: the signature, IHDR first with valid fields, every chunk inside
// the file with its CRC right, no unknown critical chunk, PLTE where the colour type needs
// it, one run of IDAT chunks whose zlib stream inflates to exactly the rows IHDR states
// (each with a valid filter byte), and IEND.

#include <string>
#include <string_view>

namespace etasim {

/// True when `bytes` start with the 8-byte PNG signature.
bool HasPngSignature(std::string_view bytes);

/// "" when `bytes` are a well-formed PNG as described above; otherwise what is wrong, one
/// short phrase without the file name (e.g. "truncated: chunk IDAT at byte 33 needs 8204
/// bytes, 4000 left").
std::string PngProblem(std::string_view bytes);

}  // namespace etasim
