// The message of the error a reader or loader throws, for tests that compare it with the expected text.
#pragma once

#include <exception>
#include <functional>
#include <string>

namespace cvs::test {

// The message of the `Error` that `action` throws; "not a <error_name>: <message>" for another
// exception, "no error" when it throws none.
template <class Error>
std::string error_message(const std::function<void()>& action, const std::string& error_name) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  } catch (const std::exception& error) {
    return "not a " + error_name + ": " + error.what();
  }
  return "no error";
}

} // namespace cvs::test
