#pragma once
#include <string>

namespace coast::post {

// Appends v exactly as printf's "%g" prints it (six significant digits, trailing zeros removed, e-notation
// below 1e-4 or from 1e6). Values that are floats of magnitude 1e-5 to 1e9 (measuretool's results) take
// an exact integer path several times faster than snprintf; anything else goes through std::to_chars,
// which is specified to print as printf does.
void appendPercentG(std::string& out, double v);
// The same into out, which has room for kPercentGMax characters; returns the end of what it wrote.
constexpr int kPercentGMax = 24;
char* writePercentG(char* out, double v);

}  // namespace coast::post
