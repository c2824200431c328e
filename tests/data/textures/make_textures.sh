#!/bin/sh
# Regenerates the JPEG inputs of tests/effects/texture_test.cpp with ImageMagick's
# `convert`. The outputs are committed beside this script; rerun it only to change them.
#
# quadrants.jpg, quadrants_progressive.jpg: 16x16, four uniform 8x8 blocks (one JPEG
#   block each, so the DCT keeps only the DC term and the colours survive to within a
#   couple of levels at quality 100 with 4:4:4 chroma):
#     top-left (220, 40, 40)   top-right (40, 220, 40)
#     bottom-left (40, 40, 220) bottom-right (230, 230, 230)
# quadrants_cmyk.jpg: the same quadrants converted to CMYK, which ImageMagick writes as
#   Adobe's inverted CMYK in YCCK form (APP14 transform 2).
# grey.jpg: 8x8 single-channel grey 128.
set -eu
cd "$(dirname "$0")"
quadrants() {
  convert -size 8x8 \
    \( xc:'rgb(220,40,40)' xc:'rgb(40,220,40)' +append \) \
    \( xc:'rgb(40,40,220)' xc:'rgb(230,230,230)' +append \) \
    -append -strip -quality 100 -sampling-factor 1x1 "$@"
}
quadrants quadrants.jpg
quadrants -interlace JPEG quadrants_progressive.jpg
quadrants -colorspace CMYK quadrants_cmyk.jpg
convert -size 8x8 xc:'rgb(128,128,128)' -colorspace Gray -strip -quality 100 grey.jpg
