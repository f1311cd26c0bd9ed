// Heap tuning for image work. Every frame allocates and frees many image-sized buffers (a 320x240
// float image is 300 KB); glibc serves blocks above its mmap threshold with mmap and returns them
// with munmap, so each one costs page faults. Measured on walk_3kmh (activegaze-cli run, stepped):
// 46 s wall, 15.6 s of it system time, without; 16 s wall, 0.5 s system with. Call once at the
// start of main(), before any image is decoded (it also sets OpenCV's decoded-size ceiling). The
// heap tuning is a no-op where the C library has no mallopt.
#pragma once

namespace ag {

void ConfigureAllocatorForImages();

}  // namespace ag
