// JPEG decoding with libjpeg-turbo's libjpeg API, from memory (jpeg_mem_src).
//
// libjpeg reports errors through error_exit, which must not return; here it formats
// the message for the caller and longjmps back to decode(), the one function that calls
// libjpeg and calls setjmp. Neither decode() nor the callbacks libjpeg calls create C++
// objects with non-trivial destructors, so a longjmp skips no destructor. All that
// decode() changes after setjmp and reads after a longjmp is in the Decoder its caller
// owns (libjpeg's structures) or in the caller's buffers, none of it a local of decode(),
// so nothing needs to be volatile.
#include "jpeg_decode.hpp"

#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>
// <jpeglib.h> needs size_t and FILE declared first.
#include <jerror.h>
#include <jpeglib.h>

#include "softlight/texture_file.hpp"

namespace softlight::jpeg {

namespace {

static_assert(JMSG_LENGTH_MAX + 64 <= kMessageSize, "room for libjpeg's message and ours");

// libjpeg's memory limit (jpeg_memory_mgr::max_memory_to_use). The most an accepted
// file needs is the coefficient buffer of a file with several scans (progressive, or
// one scan per component): 64 coefficients of 2 bytes per 8x8 block, so 2 bytes per
// sample, for up to 4 full-size components of at most kMaxTextureTexels, which is
// 2 * kMaxTextureDecodeBytes (128 MiB). The slack covers the blocks that pad each
// component to whole MCUs (under 3 MiB at 8192x2048) and libjpeg's strip buffers and
// tables. A file that would need more is refused (libjpeg asks for a backing store,
// which Debian's build does not have) instead of being given the memory.
constexpr std::size_t kMaxDecoderMemory = 2 * kMaxTextureDecodeBytes + (std::size_t{16} << 20);

// libjpeg's error manager, with the place to jump back to and the caller's message
// buffer. `pub` comes first, so the jpeg_error_mgr* libjpeg holds is this struct's
// address.
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char* message;  // kMessageSize bytes
};

ErrorManager* error_manager(j_common_ptr cinfo) { return reinterpret_cast<ErrorManager*>(cinfo->err); }

// error_exit: every libjpeg error, and the warnings emit_message passes on.
[[noreturn]] void refuse(j_common_ptr cinfo) {
  ErrorManager* errors = error_manager(cinfo);
  char text[JMSG_LENGTH_MAX];
  (*cinfo->err->format_message)(cinfo, text);
  const int code = cinfo->err->msg_code;
  if (code == JERR_NO_BACKING_STORE) {
    // What libjpeg does when its coefficient buffers would exceed max_memory_to_use.
    std::snprintf(errors->message, kMessageSize, "JPEG image needs more than %zu MiB of decoder memory (%s)",
                  kMaxDecoderMemory >> 20, text);
  } else if (code == JERR_OUT_OF_MEMORY) {
    std::snprintf(errors->message, kMessageSize, "cannot decode JPEG data (%s)", text);
  } else {
    // Most of libjpeg's warnings start with these words; said once is enough.
    static const char kPrefix[] = "Corrupt JPEG data: ";
    const bool prefixed = std::strncmp(text, kPrefix, sizeof kPrefix - 1) == 0;
    std::snprintf(errors->message, kMessageSize, "corrupt JPEG data (%s)",
                  prefixed ? text + sizeof kPrefix - 1 : text);
  }
  std::longjmp(errors->jump, 1);
}

// emit_message: msg_level -1 is a warning, 0 and above trace output. libjpeg warns
// where it recovers from corrupt data by guessing: a scan that ends early (a cut file,
// JWRN_JPEG_EOF, or one cut and patched, JWRN_HIT_MARKER) is filled with zero bits,
// which shows as grey; a bad Huffman code, a broken restart sequence or an
// inconsistent progression is skipped over. A texture must not silently come out
// wrong, so every warning refuses the file, except stray bytes before a marker
// (JWRN_EXTRANEOUS_DATA): libjpeg skips them and the picture is complete.
void emit_message(j_common_ptr cinfo, int msg_level) {
  if (msg_level < 0 && cinfo->err->msg_code != JWRN_EXTRANEOUS_DATA) (*cinfo->err->error_exit)(cinfo);
}

// output_message: nothing goes to stderr.
void output_message(j_common_ptr) {}

// progress_monitor: libjpeg calls it between the units of work it does, scans
// included, so a file with more than kMaxJpegScans scans is stopped soon after its
// first excess SOS marker. texture_load.cpp's structure walk counts the scans before
// decoding; this holds the limit even where that count and libjpeg's reading differ.
void check_scan_count(j_common_ptr cinfo) {
  if (!cinfo->is_decompressor) return;
  const int scans = reinterpret_cast<j_decompress_ptr>(cinfo)->input_scan_number;
  if (scans > kMaxJpegScans) {
    ErrorManager* errors = error_manager(cinfo);
    std::snprintf(errors->message, kMessageSize, "JPEG data has more than %d scans; the limit is %d",
                  kMaxJpegScans, kMaxJpegScans);
    std::longjmp(errors->jump, 1);
  }
}

// a * b / 255, rounded to nearest.
JSAMPLE multiply(unsigned a, unsigned b) { return static_cast<JSAMPLE>((a * b + 127) / 255); }

// CMYK samples to RGBA in place. JPEG's CMYK stores ink amounts (255 = full ink);
// Adobe's, which Photoshop writes and libjpeg's documentation describes, stores them
// inverted (255 = no ink), and libjpeg's YCCK-to-CMYK conversion gives the same
// inverted values. With c and k the inverted values, R = c * k / 255, and so on (what
// stb_image did with Adobe files too).
void cmyk_to_rgba(JSAMPLE* row, JDIMENSION width, bool inverted) {
  for (JDIMENSION x = 0; x < width; ++x, row += 4) {
    unsigned c = row[0], m = row[1], y = row[2], k = row[3];
    if (!inverted) {
      c = 255 - c;
      m = 255 - m;
      y = 255 - y;
      k = 255 - k;
    }
    row[0] = multiply(c, k);
    row[1] = multiply(m, k);
    row[2] = multiply(y, k);
    row[3] = 255;
  }
}

// Refusals decode() finds itself, after libjpeg accepted what it read: through the
// same jump as libjpeg's own, so that there is one way out.
[[noreturn]] void refuse_with(j_common_ptr cinfo, const char* text) {
  ErrorManager* errors = error_manager(cinfo);
  std::snprintf(errors->message, kMessageSize, "corrupt JPEG data (%s)", text);
  std::longjmp(errors->jump, 1);
}

// What libjpeg works with, owned by decode()'s caller.
struct Decoder {
  jpeg_decompress_struct cinfo;
  ErrorManager errors;
  jpeg_progress_mgr progress;
};

bool decode(Decoder* d, const std::uint8_t* data, std::size_t size, JDIMENSION width, JDIMENSION height,
            std::uint8_t* rgba, char* message) {
  j_decompress_ptr cinfo = &d->cinfo;
  j_common_ptr common = reinterpret_cast<j_common_ptr>(cinfo);
  cinfo->err = jpeg_std_error(&d->errors.pub);
  d->errors.pub.error_exit = refuse;
  d->errors.pub.emit_message = emit_message;
  d->errors.pub.output_message = output_message;
  d->errors.message = message;
  d->progress.progress_monitor = check_scan_count;
  message[0] = '\0';

  if (setjmp(d->errors.jump)) {
    // refuse(), refuse_with() or check_scan_count() wrote the message.
    jpeg_destroy_decompress(cinfo);
    return false;
  }
  jpeg_create_decompress(cinfo);
  cinfo->mem->max_memory_to_use = static_cast<long>(kMaxDecoderMemory);
  cinfo->progress = &d->progress;
  jpeg_mem_src(cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(cinfo, TRUE);
  if (cinfo->image_width != width || cinfo->image_height != height) {
    refuse_with(common, "libjpeg reads a different frame size");
  }
  // 1 component: grey; 3: YCbCr or RGB; 4: CMYK or YCCK, which libjpeg gives as CMYK.
  const bool cmyk = cinfo->num_components == 4;
  if (cinfo->num_components != 1 && cinfo->num_components != 3 && !cmyk) {
    refuse_with(common, "not 1, 3 or 4 colour components");
  }
  cinfo->out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
  jpeg_start_decompress(cinfo);
  if (cinfo->output_width != width || cinfo->output_height != height || cinfo->output_components != 4) {
    refuse_with(common, "unexpected output layout");
  }
  const std::size_t stride = std::size_t{width} * 4;
  while (cinfo->output_scanline < height) {
    constexpr JDIMENSION kRowsPerCall = 8;
    JSAMPROW rows[kRowsPerCall];
    const JDIMENSION first = cinfo->output_scanline;
    const JDIMENSION count = height - first < kRowsPerCall ? height - first : kRowsPerCall;
    for (JDIMENSION i = 0; i < count; ++i) rows[i] = rgba + (first + i) * stride;
    const JDIMENSION got = jpeg_read_scanlines(cinfo, rows, count);
    if (got == 0) refuse_with(common, "the decoder returned no rows");
    if (cmyk) {
      for (JDIMENSION i = 0; i < got; ++i) cmyk_to_rgba(rows[i], width, cinfo->saw_Adobe_marker);
    }
  }
  jpeg_finish_decompress(cinfo);
  jpeg_destroy_decompress(cinfo);
  return true;
}

}  // namespace

bool decode_rgba8(const std::uint8_t* data, std::size_t size, int width, int height, std::uint8_t* rgba,
                  char (&message)[kMessageSize]) {
  if (width < 1 || height < 1) {
    std::snprintf(message, kMessageSize, "JPEG image has size %dx%d", width, height);
    return false;
  }
  // Zeroed, so that jpeg_destroy_decompress is safe even where jpeg_create_decompress
  // stopped part way.
  Decoder decoder{};
  return decode(&decoder, data, size, static_cast<JDIMENSION>(width), static_cast<JDIMENSION>(height), rgba,
                message);
}

}  // namespace softlight::jpeg
