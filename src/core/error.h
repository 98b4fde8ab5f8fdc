// The one error style of GameComic: input errors carry the place in the input that is wrong.
//
// An InputError is thrown where bad input is read and turned into a message and exit status 1
// only in main. A UsageError is a command line that does not fit together (exit status 2).
// Programmer errors are assertions, not exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace gamecomic {

// A place in an input file. line 0 means the whole file (for instance when it is empty).
struct FileLoc {
  std::string file;
  int line = 0;

  // "file:line" or just "file" when the line is unknown.
  std::string str() const;
};

class InputError : public std::runtime_error {
 public:
  // what() is "file:line: message".
  InputError(FileLoc loc, const std::string& message);

  const FileLoc& loc() const { return loc_; }
  // The message without the place.
  const std::string& message() const { return message_; }

 private:
  FileLoc loc_;
  std::string message_;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gamecomic
