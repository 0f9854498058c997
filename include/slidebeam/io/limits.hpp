#pragma once
// The size limits of a case, the same for every model kind that shares them, each refused
// at parse time with the limit named (docs/reliability.md "Limits": the memory they imply).
namespace slidebeam::io {

/// Elements of a 2D or 3D frame mesh (about 1.1 KiB per 2D element in a dynamic run).
constexpr int kMaxFrameElements = 1000000;
/// Elements of a finite-element sliding beam (its band is re-factorized every iteration).
constexpr int kMaxSlidingElements = 100000;
/// Static load increments and time steps of one run.
constexpr int kMaxIncrements = 100000000;
constexpr double kMaxTimeSteps = 1e9;
/// Any integer of a case file.
constexpr long long kMaxInteger = 1000000000LL;

}  // namespace slidebeam::io
