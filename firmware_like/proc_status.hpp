#pragma once
// One field of /proc/self/status ("Threads:", "CapEff:", …), read at set-up time: it opens a
// file, so it stays out of any loop's step().

namespace ace::rt {

// The number after "<field>:" in base `base` (10 for counts, 16 for capability masks); false
// when the file or the field is missing or the value does not parse.
bool read_proc_self_status(const char* field, unsigned long long& value, int base) noexcept;

}  // namespace ace::rt
