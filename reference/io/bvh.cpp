#include "reference/io/bvh.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "reference/io/atomic_file.hpp"

namespace locoid::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Shows a token in an error message, shortened and with unprintable bytes escaped.
std::string quote(std::string_view s) {
  std::string r = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 32 && c < 127) {
      r += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      r += "\\x";
      r += hex[c >> 4];
      r += hex[c & 15];
    }
  }
  if (s.size() > 40) r += "...";
  return r + "'";
}

class Parser {
 public:
  Parser(std::string_view text, const std::filesystem::path& file, const BvhReadOptions& options)
      : text_(text), file_(file), opt_(options) {}

  BvhFile parse() {
    if (!(std::isfinite(opt_.scale) && opt_.scale > 0))
      fail(line_, "expected a scale > 0, got " + std::to_string(opt_.scale));
    BvhFile out;
    const std::string_view first = token();
    if (first != "HIERARCHY")
      fail(token_line_,
           "expected HIERARCHY, got " + (first.empty() ? std::string("end of file") : quote(first)),
           "is this a BVH file?");
    const std::string_view root = token();
    if (root != "ROOT")
      fail(token_line_,
           "expected ROOT, got " + (root.empty() ? std::string("end of file") : quote(root)),
           "a hierarchy needs exactly one ROOT joint");
    parse_joint(out.skeleton, -1, 0);
    const std::string_view motion = token();
    if (motion == "ROOT")
      fail(token_line_, "expected MOTION, got a second ROOT", "only one root is supported");
    if (motion != "MOTION")
      fail(token_line_,
           "expected MOTION, got " + (motion.empty() ? std::string("end of file") : quote(motion)));
    parse_motion(out);
    if (opt_.scale != 1.0) {
      out.skeleton.scale(opt_.scale);
      for (int j = 0; j < out.skeleton.size(); ++j)
        for (std::size_t i = 0; i < out.skeleton.joint(j).channels.size(); ++i)
          if (!is_rotation(out.skeleton.joint(j).channels[i]))
            out.motion.values.col(out.skeleton.first_channel(j) + static_cast<int>(i)) *=
                opt_.scale;
    }
    return out;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem, const std::string& hint = {}) const {
    throw FileError(file_, "line " + std::to_string(line), problem, hint);
  }

  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  // Next whitespace-separated token, or "" at the end of the text.
  std::string_view token() {
    skip_space();
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  // The rest of the current line, trimmed (joint names may contain spaces).
  std::string_view rest_of_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n' && is_space(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::size_t end = pos_;
    while (end > start && is_space(text_[end - 1])) --end;
    return text_.substr(start, end - start);
  }

  void expect(std::string_view word, const char* context) {
    const std::string_view t = token();
    if (t != word)
      fail(token_line_,
           "expected '" + std::string(word) + "' " + context + ", got " +
               (t.empty() ? std::string("end of file (truncated?)") : quote(t)));
  }

  double number(std::string_view t, const char* what) const {
    if (t.empty())
      fail(token_line_, std::string("expected ") + what + ", got end of file (truncated?)");
    std::string_view s = t;
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(token_line_, std::string("expected ") + what + ", got " + quote(t) + ", out of range");
    if (ec != std::errc() || ptr != s.data() + s.size())
      fail(token_line_, std::string("expected ") + what + ", got non-numeric " + quote(t));
    if (!std::isfinite(v))
      fail(token_line_,
           std::string("expected ") + what + ", got " + quote(t),
           "NaN and Inf are not allowed");
    return v;
  }

  Eigen::Vector3d vector3(const char* what) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = number(token(), what);
    return v;
  }

  std::string joint_name(const char* keyword, bool& brace_taken) {
    const int line = line_;
    std::string_view name = rest_of_line();
    brace_taken = false;
    if (!name.empty() && name.back() == '{') {
      brace_taken = true;
      name.remove_suffix(1);
      while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    }
    if (name.empty())
      fail(line, std::string("expected a joint name after ") + keyword + ", got none");
    return std::string(name);
  }

  void parse_joint(Skeleton& skeleton, int parent, int depth) {
    const int line = token_line_;
    if (depth > opt_.max_depth)
      fail(line, "joints nested deeper than " + std::to_string(opt_.max_depth));
    if (skeleton.size() >= opt_.max_joints)
      fail(line, "more than " + std::to_string(opt_.max_joints) + " joints");
    bool brace = false;
    Joint joint;
    joint.name = joint_name(parent < 0 ? "ROOT" : "JOINT", brace);
    joint.parent = parent;
    if (skeleton.find(joint.name))
      fail(line, "duplicate joint name " + quote(joint.name), "joint names must be unique");
    if (!brace) expect("{", ("after joint " + quote(joint.name)).c_str());
    bool have_offset = false, have_channels = false;
    int index = -1;
    while (true) {
      const std::string_view t = token();
      if (t == "OFFSET") {
        if (have_offset || index >= 0)
          fail(token_line_,
               "unexpected OFFSET in joint " + quote(joint.name),
               "OFFSET comes once, before the child joints");
        joint.offset = vector3("an OFFSET value");
        have_offset = true;
      } else if (t == "CHANNELS") {
        if (have_channels || index >= 0)
          fail(token_line_,
               "unexpected CHANNELS in joint " + quote(joint.name),
               "CHANNELS comes once, before the child joints");
        parse_channels(joint);
        have_channels = true;
      } else if (t == "JOINT" || t == "End") {
        if (!have_offset) fail(token_line_, "joint " + quote(joint.name) + " has no OFFSET");
        if (index < 0) index = add(skeleton, joint, line);
        if (t == "JOINT") {
          parse_joint(skeleton, index, depth + 1);
        } else {
          parse_end_site(skeleton, index);
        }
      } else if (t == "}") {
        if (!have_offset) fail(token_line_, "joint " + quote(joint.name) + " has no OFFSET");
        if (index < 0) add(skeleton, joint, line);
        return;
      } else if (t.empty()) {
        fail(token_line_,
             "file ends inside joint " + quote(joint.name) + ", expected '}'",
             "the file is truncated");
      } else {
        fail(token_line_,
             "unknown keyword " + quote(t) + " in joint " + quote(joint.name),
             "expected OFFSET, CHANNELS, JOINT, End Site or '}'");
      }
    }
  }

  int add(Skeleton& skeleton, const Joint& joint, int line) {
    try {
      return skeleton.add_joint(joint);
    } catch (const std::invalid_argument& e) {
      fail(line, e.what());
    }
  }

  void parse_channels(Joint& joint) {
    const std::string_view count_text = token();
    const int line = token_line_;
    int n = -1;
    const auto [ptr, ec] =
        std::from_chars(count_text.data(), count_text.data() + count_text.size(), n);
    if (ec != std::errc() || ptr != count_text.data() + count_text.size() || n < 0 || n > 6)
      fail(line, "expected a channel count from 0 to 6, got " + quote(count_text));
    for (int i = 0; i < n; ++i) {
      const std::string_view name = token();
      const auto c = parse_channel(name);
      if (!c) {
        if (name == "JOINT" || name == "End" || name == "}" || name.empty())
          fail(line,
               "CHANNELS declares " + std::to_string(n) + " channels, got " + std::to_string(i),
               "the count must match the channel names");
        fail(token_line_,
             "unknown channel name " + quote(name),
             "expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
      }
      for (Channel have : joint.channels)
        if (have == *c)
          fail(token_line_,
               "channel " + quote(name) + " appears twice in joint " + quote(joint.name));
      joint.channels.push_back(*c);
    }
  }

  void parse_end_site(Skeleton& skeleton, int index) {
    const int line = token_line_;
    std::string_view rest = rest_of_line();
    bool brace = false;
    if (rest.size() >= 4 && rest.substr(0, 4) == "Site") {
      rest.remove_prefix(4);
      while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
      if (rest == "{") brace = true;
    } else {
      fail(line, "expected 'End Site', got 'End " + std::string(rest.substr(0, 20)) + "'");
    }
    if (skeleton.joint(index).end_site)
      fail(line, "joint " + quote(skeleton.joint(index).name) + " has two End Sites");
    if (!brace) expect("{", "after End Site");
    expect("OFFSET", "in End Site");
    const Eigen::Vector3d offset = vector3("an End Site OFFSET value");
    expect("}", "closing End Site");
    skeleton.set_end_site(index, offset);
  }

  void parse_motion(BvhFile& out) {
    const int channels = out.skeleton.channel_count();
    // "Frames:" N
    std::string_view t = token();
    if (t == "Frames")
      expect(":", "after Frames");
    else if (t != "Frames:")
      fail(token_line_,
           "expected 'Frames:', got " + (t.empty() ? std::string("end of file") : quote(t)));
    const std::string_view frames_text = token();
    const int frames_line = token_line_;
    unsigned long long frames = 0;
    {
      const auto [ptr, ec] =
          std::from_chars(frames_text.data(), frames_text.data() + frames_text.size(), frames);
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && frames > opt_.max_frames))
        fail(frames_line,
             "declares " + std::string(frames_text.substr(0, 30)) +
                 " frames, more than the limit " + std::to_string(opt_.max_frames),
             "the header is wrong, or raise BvhReadOptions::max_frames");
      if (ec != std::errc() || ptr != frames_text.data() + frames_text.size())
        fail(frames_line,
             "expected a frame count, got " +
                 (frames_text.empty() ? std::string("end of file") : quote(frames_text)));
    }
    // "Frame Time:" dt
    t = token();
    if (t != "Frame")
      fail(token_line_,
           "expected 'Frame Time:', got " + (t.empty() ? std::string("end of file") : quote(t)));
    t = token();
    if (t == "Time")
      expect(":", "after Frame Time");
    else if (t != "Time:")
      fail(token_line_, "expected 'Frame Time:', got 'Frame " + std::string(t.substr(0, 20)) + "'");
    const double dt = number(token(), "a frame time in seconds");
    if (!(dt > 0)) fail(token_line_, "expected a frame time > 0 s, got " + std::to_string(dt));
    out.motion.frame_time_s = dt;
    if (!rest_of_line().empty()) fail(line_, "unexpected text after the frame time");

    // Each value needs at least one character and one separator: refuse a count the rest of the
    // file cannot hold before allocating anything.
    const std::size_t remaining = text_.size() - pos_;
    if (channels > 0 && frames > 0 &&
        (frames > remaining / (2 * static_cast<std::size_t>(channels)) + 1))
      fail(frames_line,
           "declares " + std::to_string(frames) + " frames of " + std::to_string(channels) +
               " values, but only " + std::to_string(remaining) + " bytes follow",
           "the file is truncated or the Frames line is wrong");
    out.motion.values.resize(static_cast<Eigen::Index>(frames), channels);
    if (channels == 0) {
      if (!token().empty()) fail(token_line_, "no channels are declared, but frame data follows");
      return;
    }
    std::size_t f = 0;
    while (true) {
      // Next non-blank line.
      skip_blank_lines();
      if (pos_ >= text_.size()) break;
      const int line = line_;
      if (f == frames)
        fail(line,
             "expected " + std::to_string(frames) + " frames, found more data",
             "the Frames line is wrong, or text follows the motion");
      int n = 0;
      while (true) {
        while (pos_ < text_.size() && text_[pos_] != '\n' && is_space(text_[pos_])) ++pos_;
        if (pos_ >= text_.size() || text_[pos_] == '\n') break;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
        token_line_ = line;
        const double v = number(text_.substr(start, pos_ - start), "a channel value");
        if (n < channels) out.motion.values(static_cast<Eigen::Index>(f), n) = v;
        ++n;
      }
      if (n != channels)
        fail(line,
             "frame " + std::to_string(f) + " has " + std::to_string(n) + " values, expected " +
                 std::to_string(channels),
             "the CHANNELS lines declare " + std::to_string(channels) +
                 " channels in total; one frame per line");
      ++f;
    }
    if (f != frames)
      fail(line_,
           "expected " + std::to_string(frames) + " frames, got " + std::to_string(f),
           "the file is truncated");
  }

  void skip_blank_lines() {
    while (true) {
      std::size_t p = pos_;
      while (p < text_.size() && text_[p] != '\n' && is_space(text_[p])) ++p;
      if (p < text_.size() && text_[p] == '\n') {
        pos_ = p + 1;
        ++line_;
        continue;
      }
      if (p >= text_.size()) pos_ = p;
      return;
    }
  }

  std::string_view text_;
  const std::filesystem::path& file_;
  const BvhReadOptions& opt_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

void append_number(std::string& out, double v, int precision) {
  char buf[64];
  if (v == 0) v = 0;  // no "-0"
  const auto r = precision < 0
                     ? std::to_chars(buf, buf + sizeof buf, v)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision);
  if (r.ec != std::errc()) throw std::logic_error("write_bvh: to_chars failed (bug in locoid)");
  out.append(buf, r.ptr);
}

void check_writable(const Skeleton& s, const Motion& m) {
  if (s.size() == 0) throw std::invalid_argument("write_bvh: expected a skeleton, got no joints");
  if (m.values.cols() != s.channel_count())
    throw std::invalid_argument("write_bvh: expected a motion with " +
                                std::to_string(s.channel_count()) + " channels, got " +
                                std::to_string(m.values.cols()));
  if (!m.values.allFinite()) throw std::invalid_argument("write_bvh: the motion holds NaN or Inf");
  if (!(std::isfinite(m.frame_time_s) && m.frame_time_s > 0))
    throw std::invalid_argument("write_bvh: expected a frame time > 0 s, got " +
                                std::to_string(m.frame_time_s));
}

}  // namespace

BvhFile parse_bvh(std::string_view text,
                  const std::filesystem::path& name,
                  const BvhReadOptions& options) {
  return Parser(text, name, options).parse();
}

BvhFile read_bvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "open", "cannot read the file: " + ec.message());
  if (size > options.max_file_bytes)
    throw FileError(path,
                    "open",
                    "file has " + std::to_string(size) + " bytes, more than the limit " +
                        std::to_string(options.max_file_bytes),
                    "raise BvhReadOptions::max_file_bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "open", "cannot open the file for reading");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw FileError(
        path,
        "read",
        "expected " + std::to_string(size) + " bytes, got " + std::to_string(in.gcount()));
  return parse_bvh(text, path, options);
}

std::string to_bvh_string(const Skeleton& s, const Motion& m, const BvhWriteOptions& options) {
  check_writable(s, m);
  std::string out = "HIERARCHY\n";
  auto indent = [&](int depth) { out.append(static_cast<std::size_t>(depth), '\t'); };
  auto vec = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      append_number(out, v[i], options.precision);
    }
    out += '\n';
  };
  // Depth-first, children in order, with an explicit stack (no recursion depth limit).
  struct Item {
    int joint;
    int depth;
    bool close;
  };
  // Joints in file (depth-first) order; the frame values are written in the same order, so a
  // skeleton whose joints are stored in another parents-first order still reads back right.
  std::vector<int> file_order;
  std::vector<Item> stack = {{0, 0, false}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const Joint& j = s.joint(it.joint);
    if (!it.close) file_order.push_back(it.joint);
    if (it.close) {
      if (j.end_site) {
        indent(it.depth + 1);
        out += "End Site\n";
        indent(it.depth + 1);
        out += "{\n";
        indent(it.depth + 2);
        out += "OFFSET";
        vec(*j.end_site);
        indent(it.depth + 1);
        out += "}\n";
      }
      indent(it.depth);
      out += "}\n";
      continue;
    }
    indent(it.depth);
    out += (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + "\n";
    indent(it.depth);
    out += "{\n";
    indent(it.depth + 1);
    out += "OFFSET";
    vec(j.offset);
    indent(it.depth + 1);
    out += "CHANNELS " + std::to_string(j.channels.size());
    for (Channel c : j.channels) {
      out += ' ';
      out += to_string(c);
    }
    out += '\n';
    stack.push_back({it.joint, it.depth, true});
    const auto& ch = s.children(it.joint);
    for (auto c = ch.rbegin(); c != ch.rend(); ++c) stack.push_back({*c, it.depth + 1, false});
  }
  out += "MOTION\nFrames: " + std::to_string(m.frames()) + "\nFrame Time: ";
  append_number(out, m.frame_time_s, -1);
  out += '\n';
  for (int f = 0; f < m.frames(); ++f) {
    bool first = true;
    for (int j : file_order) {
      const int c0 = s.first_channel(j);
      for (std::size_t i = 0; i < s.joint(j).channels.size(); ++i) {
        if (!first) out += ' ';
        first = false;
        append_number(out, m.values(f, c0 + static_cast<int>(i)), options.precision);
      }
    }
    out += '\n';
  }
  return out;
}

void write_bvh(std::ostream& out,
               const Skeleton& s,
               const Motion& m,
               const BvhWriteOptions& options) {
  out << to_bvh_string(s, m, options);
}

void write_bvh_file(const std::filesystem::path& path,
                    const Skeleton& s,
                    const Motion& m,
                    const BvhWriteOptions& options) {
  write_text_atomic(path, to_bvh_string(s, m, options));
}

}  // namespace locoid::io
