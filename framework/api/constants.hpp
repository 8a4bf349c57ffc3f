#pragma once
// Physical constants, CODATA 2018.
namespace coagulum {
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double eps0 = 8.8541878128e-12;  // F m^-1
inline constexpr double k_B = 1.380649e-23;       // J K^-1
}  // namespace coagulum
