#pragma once
// Reading and writing "liondance-motion/1" documents (see the README).

#include <string>

#include <nlohmann/json.hpp>

#include "liondance/animator/motion.h"

namespace liondance {

nlohmann::json motionToJson(const Motion& motion);
/// Parses and checks a motion document (format, joint list, finite numbers,
/// frame count). Throws InputError naming `file` and the JSON pointer.
Motion motionFromJson(const nlohmann::json& document, const std::string& file);
Motion loadMotion(const std::string& path);
/// The document as saveMotion writes it: one frame per line, byte-for-byte
/// the same for the same motion.
std::string motionToText(const Motion& motion);
/// Writes through a temporary file (atomic_file.h).
void saveMotion(const std::string& path, const Motion& motion);

}  // namespace liondance
