#pragma once
// The one exception type for bad user input (shape files, scenarios, CLI values). Its message
// names the file, the field (a JSON path such as /agents/3/goal) and the reason, so that the CLI
// can print it unchanged and exit with code 2.
#include <stdexcept>
#include <string>

namespace matrvo {

class InputError : public std::runtime_error {
  public:
    InputError(std::string file, std::string field, std::string reason)
        : std::runtime_error(format(file, field, reason)),
          file_(std::move(file)),
          field_(std::move(field)),
          reason_(std::move(reason)) {}

    const std::string& file() const { return file_; }
    const std::string& field() const { return field_; }
    const std::string& reason() const { return reason_; }

  private:
    static std::string format(const std::string& file, const std::string& field,
                              const std::string& reason) {
        std::string s = file.empty() ? std::string("<input>") : file;
        if (!field.empty()) s += ": " + field;
        return s + ": " + reason;
    }
    std::string file_, field_, reason_;
};

}  // namespace matrvo
