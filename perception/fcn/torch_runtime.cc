#include "tracepick/perception/fcn/torch_runtime.h"

#include <malloc.h>

#include <algorithm>
#include <thread>

#include <ATen/Parallel.h>

namespace tracepick::perception {

void TuneMallocForLibtorch() {
  // Keep buffers up to 32 MiB on the heap (not mmap) and never trim below 1 GiB.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

void SetTorchThreads(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(threads);
}

int TorchThreads() { return at::get_num_threads(); }

}  // namespace tracepick::perception
