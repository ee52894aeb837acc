#include "reference/locomotion/sub_model_exchange.hpp"

#include <cstddef>
#include <stdexcept>
#include <utility>

namespace locoid {
namespace {

// The first value of a message says what follows.
constexpr double kModelTag = 0, kErrorTag = 1;

class Writer {
 public:
  void number(double value) { out_.push_back(value); }
  void matrix(const Eigen::MatrixXd& M) {
    number(static_cast<double>(M.rows()));
    number(static_cast<double>(M.cols()));
    out_.insert(out_.end(), M.data(), M.data() + M.size());
  }
  void text(const std::string& s) {
    number(static_cast<double>(s.size()));
    for (const char c : s) number(static_cast<double>(static_cast<unsigned char>(c)));
  }
  std::vector<double> take() { return std::move(out_); }

 private:
  std::vector<double> out_;
};

class Reader {
 public:
  explicit Reader(std::span<const double> values) : values_(values) {}
  double number() {
    if (next_ >= values_.size())
      throw std::logic_error("decode_sub_model: the message ends early (bug in locoid)");
    return values_[next_++];
  }
  Eigen::Index count() { return static_cast<Eigen::Index>(number()); }
  Eigen::MatrixXd matrix() {
    const Eigen::Index rows = count(), cols = count();
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = number();
    return M;
  }
  std::string text() {
    std::string s(static_cast<std::size_t>(count()), '\0');
    for (char& c : s) c = static_cast<char>(static_cast<unsigned char>(number()));
    return s;
  }
  void expect_end() const {
    if (next_ != values_.size())
      throw std::logic_error("decode_sub_model: values left over (bug in locoid)");
  }

 private:
  std::span<const double> values_;
  std::size_t next_ = 0;
};

}  // namespace

std::vector<double> encode_sub_model(const SubModel& m) {
  Writer w;
  w.number(kModelTag);
  for (const Eigen::MatrixXd* M : {&m.model.A, &m.model.B, &m.model.C, &m.model.D}) w.matrix(*M);
  w.matrix(m.operating_point.u_mean);
  w.matrix(m.operating_point.y_mean);
  w.number(static_cast<double>(m.x0.size()));
  for (const Eigen::VectorXd& x0 : m.x0) w.matrix(x0);
  w.matrix(m.singular_values);
  w.number(static_cast<double>(m.block_rows));
  w.number(static_cast<double>(m.principal_outputs));
  w.text(m.status);
  w.text(m.message);
  return w.take();
}

SubModel decode_sub_model(std::span<const double> values) {
  Reader r(values);
  if (r.number() != kModelTag)
    throw std::logic_error("decode_sub_model: not a sub-model message (bug in locoid)");
  SubModel m;
  for (Eigen::MatrixXd* M : {&m.model.A, &m.model.B, &m.model.C, &m.model.D}) *M = r.matrix();
  m.operating_point.u_mean = r.matrix();
  m.operating_point.y_mean = r.matrix();
  m.x0.resize(static_cast<std::size_t>(r.count()));
  for (Eigen::VectorXd& x0 : m.x0) x0 = r.matrix();
  m.singular_values = r.matrix();
  m.block_rows = r.count();
  m.principal_outputs = r.count();
  m.status = r.text();
  m.message = r.text();
  r.expect_end();
  return m;
}

SubModel share_sub_model(Communicator& comm, int owner, const SubModelOutcome& outcome) {
  std::vector<double> message;
  if (comm.rank() == owner) {
    if (outcome.model) {
      message = encode_sub_model(*outcome.model);
    } else {
      Writer w;
      w.number(kErrorTag);
      w.text(outcome.error);
      message = w.take();
    }
  }
  share(comm, owner, message);
  if (!message.empty() && message.front() == kErrorTag) {
    Reader r(std::span<const double>(message).subspan(1));
    throw std::invalid_argument(r.text());
  }
  return decode_sub_model(message);
}

}  // namespace locoid
