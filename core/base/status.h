#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "core/base/check.h"

namespace ego {

// What kind of failure a Status reports. Data-dependent failures and bad user
// input are Status values; programmer errors are EGO_CHECK failures (core/base/check.h).
enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // A flag, option or parameter out of range.
  kNotFound,         // A file or stream that does not exist.
  kDataLoss,         // A file that exists but is corrupt, truncated or of the wrong kind.
  kUnsupported,      // A valid input this build cannot handle.
  kFailedPrecondition,
  kInternal,   // A library call failed for a reason we did not foresee.
  kCancelled,  // Stopped on request (signal).
};

const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return {}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // "data loss: video.mp4: no video stream" style, for one-line errors.
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgumentError(std::string m) {
  return {StatusCode::kInvalidArgument, std::move(m)};
}
inline Status NotFoundError(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status DataLossError(std::string m) { return {StatusCode::kDataLoss, std::move(m)}; }
inline Status UnsupportedError(std::string m) { return {StatusCode::kUnsupported, std::move(m)}; }
inline Status InternalError(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
inline Status CancelledError(std::string m) { return {StatusCode::kCancelled, std::move(m)}; }

// A value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : data_(std::move(value)) {}        // NOLINT(google-explicit-constructor)
  StatusOr(Status status) : data_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    EGO_CHECK(!std::get<Status>(data_).ok());           // A StatusOr needs a value or an error.
  }

  bool ok() const { return std::holds_alternative<T>(data_); }
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(data_); }

  const T& value() const& {
    EGO_CHECK(ok());
    return std::get<T>(data_);
  }
  T& value() & {
    EGO_CHECK(ok());
    return std::get<T>(data_);
  }
  T&& value() && {
    EGO_CHECK(ok());
    return std::get<T>(std::move(data_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  std::variant<Status, T> data_;
};

}  // namespace ego

// Returns from the calling function when `expr` (a Status) is not ok.
#define EGO_RETURN_IF_ERROR(expr)              \
  do {                                         \
    ::ego::Status ego_status_ = (expr);        \
    if (!ego_status_.ok()) return ego_status_; \
  } while (false)

// EGO_ASSIGN_OR_RETURN(auto video, OpenVideo(path)): evaluates `expr` (a
// StatusOr), returns its Status from the calling function when it is not ok,
// else moves its value into `lhs`.
#define EGO_ASSIGN_OR_RETURN(lhs, expr) \
  EGO_ASSIGN_OR_RETURN_IMPL_(EGO_STATUS_CONCAT_(ego_statusor_, __LINE__), lhs, expr)
#define EGO_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                               \
  if (!tmp.ok()) return tmp.status();              \
  lhs = std::move(tmp).value()
#define EGO_STATUS_CONCAT_(a, b) EGO_STATUS_CONCAT_INNER_(a, b)
#define EGO_STATUS_CONCAT_INNER_(a, b) a##b
