#pragma once
// The domain kind `q(M,N[,ROUNDING][,OVERFLOW])` of signed fixed-point words (q_format.hpp), e.g.
// `domain s = q(3,12,nearest,saturate)`; defaults nearest and saturate. Values print as exact
// decimals ("-1.25"); parse() reads decimals and rounds them to the word (a value out of range is
// not a value of the domain). Also the named domain `qstatus` = {ok, sat, wrap}, the status signal
// of fixed-point arithmetic (blocks *_ovf).
#include <memory>
#include <string>

#include "engine/domain.hpp"
#include "models/control/fixed_point/q_format.hpp"

namespace mvl::control {

class QDomain final : public Domain {
 public:
  QDomain(std::string name, QFormat format) : Domain(std::move(name)), format_(format) {}
  const QFormat& qformat() const { return format_; }
  std::uint64_t size() const override {
    return format_.width() == 64 ? 0 : std::uint64_t{1} << format_.width();
  }
  std::string format(Value v) const override { return format_q(v, format_); }
  std::optional<Value> parse(std::string_view text) const override;

 private:
  QFormat format_;
};

inline constexpr std::uint32_t kMaxQWidth = 64;

// A q domain (m + n + 1 <= 64 is the caller's check: make_q_domain).
std::shared_ptr<QDomain> make_q_domain(std::string name, QFormat format, std::string* why);
// The status domain {ok, sat, wrap} (codes of QStatus).
std::shared_ptr<const Domain> qstatus_domain();

}  // namespace mvl::control
