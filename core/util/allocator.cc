#include "core/util/allocator.h"

#include <cstddef>  // defines __GLIBC__ on glibc
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ag {

void ConfigureAllocatorForImages() {
  // OpenCV's own ceiling on decoded image size (read once, at its first decode), behind the
  // header checks of ReadImageFile: 8192 x 8192 pixels, unless the user set it.
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "67108864", 0);
#if defined(__GLIBC__)
  // Keep freed image buffers in the heap for reuse: no mmap below 256 MB, no trimming below
  // 256 MB free, and grow the heap 64 MB at a time.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

}  // namespace ag
