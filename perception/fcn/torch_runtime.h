#pragma once

namespace tracepick::perception {

/// Process-wide libtorch settings. Call TuneMallocForLibtorch() first thing in main() of any
/// program that runs the FCN: glibc malloc otherwise hands libtorch's activation buffers back to
/// the kernel after every layer, and the page faults make inference 6-10x slower (DESIGN.md).
void TuneMallocForLibtorch();

/// Sets libtorch's intra-op thread pool size (it starts at 1 on this machine). threads <= 0 means
/// one per hardware thread. Process-wide: call it once from main(), never per inference.
void SetTorchThreads(int threads);
int TorchThreads();

}  // namespace tracepick::perception
