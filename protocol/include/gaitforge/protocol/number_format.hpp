// Number formatting of the three wire dialects, locale-free and without iostreams.
#pragma once

#include <cstdint>
#include <string>

namespace gaitforge::protocol {

// Agent port, server -> agent (PROTOCOL.md §2.2): printf "%.2f" exactly, including "-0.00" and
// "nan"/"inf" as glibc prints them.
void append_fixed2(std::string& out, double value);

// Monitor port (§8.2): what a default-formatted C++ ostream prints, i.e. "%g" with 6 significant
// digits: "0.042", "30", "-0", "1e-05", "4.37114e-08".
void append_stream_default(std::string& out, double value);

// Agent -> server and trainer commands: the shortest text that reads back to the same double
// ("0", "-3", "0.5", "1e-05"), as the recorded agents write whole numbers.
void append_shortest(std::string& out, double value);

void append_int(std::string& out, std::int64_t value);

}  // namespace gaitforge::protocol
