#pragma once
// Errors in user input (scene, plan and motion files, command-line values).
// Every message names the file, the field as a JSON pointer, and what is wrong
// ("scene.json: /render/width: must be 16..8192 pixels"); an error in a
// value that comes from no file names the setting instead ("render.size:
// ...", "frames: ..."): libraries know settings, not flags, and the
// command-line program names the flag that gave the setting (cli/flags.h).
// It turns an InputError into exit code 2.

#include <stdexcept>
#include <string>

namespace liondance {

class InputError : public std::runtime_error {
 public:
  /// `file`: the path as the user gave it; `pointer`: RFC 6901 JSON pointer of
  /// the offending field ("" for the whole document); `reason`: what is wrong.
  InputError(std::string file, std::string pointer, std::string reason);
  /// An error in setting `name` ("render.size", "frames"), given by no file.
  static InputError setting(std::string name, std::string reason);
  /// An error in command-line option `name` ("--size"): no file. For cli/
  /// alone, which knows the flags.
  static InputError option(std::string name, std::string reason);

  const std::string& file() const { return file_; }        ///< "" for a command-line option
  const std::string& pointer() const { return pointer_; }  ///< or the setting's or option's name
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string pointer_;
  std::string reason_;
};

}  // namespace liondance
