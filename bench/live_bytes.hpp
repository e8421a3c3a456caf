// Bytes the program has allocated and not freed (malloc_usable_size of each live block), counted by
// the replacement operator new / delete in live_bytes.cpp. Add that source to a benchmark program
// to measure what a step allocates: live_bytes() after minus before.
#pragma once

namespace pathrail_bench {

long long live_bytes() noexcept;

}  // namespace pathrail_bench
