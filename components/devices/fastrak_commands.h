// FASTRAK host commands: the bytes a host sends to the device. Part of the FASTRAK protocol
// (fastrak_protocol.h).
#pragma once

#include <array>
#include <span>
#include <string>

namespace tactus::devices::fastrak {

// Command letters. The builders below are CR-terminated where the device needs it.
inline constexpr char kPoll = 'P';
inline constexpr char kContinuousOn = 'C';
inline constexpr char kContinuousOff = 'c';
inline constexpr char kAsciiOutput = 'F';
inline constexpr char kBinaryOutput = 'f';
inline constexpr char kInches = 'U';
inline constexpr char kCentimetres = 'u';
inline constexpr char kStatusQuery = 'S';
inline constexpr char kCompensationOn = 'D';
inline constexpr char kCompensationOff = 'd';
inline constexpr char kFactoryDefaults = 'W';
inline constexpr char kBuiltInTest = 'T';
inline constexpr char kSaveConfig = 0x0B;  // ^K
inline constexpr char kReinit = 0x19;      // ^Y
inline constexpr char kXon = 0x11;         // ^Q resume output
inline constexpr char kXoff = 0x13;        // ^S suspend output

std::string output_list(int station, std::span<const int> items);   // "O1,2,11,0\r"
std::string output_list_query(int station);                         // "O1\r"
std::string station_state(int station, bool on);                    // "l1,1\r"
std::string station_query(int station);                             // "l1\r"
std::string hemisphere(int station, double x, double y, double z);  // "H1,1,0,0\r"
// `x` (position) or `v` (attitude) adaptive filter: "x0.2,0.2,0.8,0.8\r".
std::string filter(char which, const std::array<double, 4>& params);
// Any letter with comma-separated numbers and CR: command('e', {1, 0}) = "e1,0\r".
std::string command(char letter, std::span<const double> params);

}  // namespace tactus::devices::fastrak
