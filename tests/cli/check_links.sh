#!/usr/bin/env bash
# The program's libraries: no GL or back-end library linked directly (they are
# opened at run time: libGL or libOpenGL ahead of libOSMesa turns every GL call
# into a silent no-op), and no image stack loaded (OpenImageIO brings ~260
# libraries, OpenCV and ffmpeg among them, into every process that links it).
#   check_links.sh PROGRAM
set -euo pipefail
bin=$1
direct=$(readelf -d "$bin")
grep -q NEEDED <<<"$direct" || { echo "readelf shows no NEEDED entries"; exit 1; }
if grep -E '\[lib(GL|OpenGL|OSMesa|EGL|GLX)\.so' <<<"$direct"; then
  echo "a GL or back-end library is linked"
  exit 1
fi
all=$(ldd "$bin")
if grep -E 'libOpenImageIO|libopencv|libavcodec|libavformat' <<<"$all"; then
  echo "the image stack is linked"
  exit 1
fi
if grep -E 'lib(GL|OpenGL|GLX)\.so' <<<"$all"; then
  echo "libGL, libOpenGL or libGLX comes in indirectly"
  exit 1
fi
count=$(wc -l <<<"$all")
echo "$count libraries"
[ "$count" -lt 40 ] || { echo "$all"; echo "too many libraries: $count"; exit 1; }
