// JPEG decoding through libjpeg-turbo (Debian's libjpeg62-turbo), behind a narrow
// interface so that only jpeg_decode.cpp sees <jpeglib.h> and its setjmp-based error
// handling.
#pragma once

#include <cstddef>
#include <cstdint>

namespace softlight {

// Most scans (SOS segments) a JPEG texture may have. Decoding passes over every block
// of a scan's components once per scan, so a small progressive file with thousands of
// nearly empty scans would keep the decoder busy for a long time; encoders write about
// 10 (libjpeg's progressive script for a colour image has 10).
constexpr int kMaxJpegScans = 256;

}  // namespace softlight

namespace softlight::jpeg {

// Room for a refusal's message: libjpeg's own text (at most 200 bytes,
// JMSG_LENGTH_MAX) and the words around it.
constexpr std::size_t kMessageSize = 320;

// Decodes the JPEG data[0, size) to 8-bit RGBA into `rgba`, which holds width x height
// x 4 bytes, rows top to bottom as in the file. width and height are the frame size the
// caller read from the file and checked against the texture limits; a file whose frame
// differs is refused. Grey and YCbCr/RGB files get alpha 255; CMYK and YCCK files are
// converted to RGB (inverted when the file has Adobe's APP14 marker, as Photoshop
// writes them).
//
// Returns true on success. Otherwise returns false with `message` holding why, for
// example "corrupt JPEG data (Premature end of JPEG file)": every libjpeg error, and
// every libjpeg warning but stray bytes before a marker, refuses the file, since
// libjpeg otherwise decodes a truncated or corrupt scan as grey and carries on. Files
// with more than kMaxJpegScans scans are refused too, and so are files whose decoding
// would need more memory than the largest accepted image needs.
bool decode_rgba8(const std::uint8_t* data, std::size_t size, int width, int height, std::uint8_t* rgba,
                  char (&message)[kMessageSize]);

}  // namespace softlight::jpeg
