#include "coral/io/wamit_mmx.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/core/units.hpp"

namespace coral::io {

const Mat6* WamitMmx::mass_over_rho(size_t b) const {
  if (b >= bodies.size()) return nullptr;
  auto it = bodies[b].matrices.find("MASS(I,J)/RHO");
  return it == bodies[b].matrices.end() ? nullptr : &it->second;
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_integer(const std::string& s) {
  long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

WamitMmx read_wamit_mmx(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open WAMIT .mmx file");
  std::vector<std::string> lines;
  for (std::string s; std::getline(in, s);) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    lines.push_back(s);
  }
  WamitMmx d;
  d.file = path;
  bool have_g = false, have_l = false, have_n = false;
  auto fail = [&](size_t k, const std::string& key, const std::string& msg) -> void {
    throw InputError({path, static_cast<int>(k + 1), key}, msg);
  };
  // number that follows `label` on line k
  auto after = [&](size_t k, const std::string& label) {
    const std::string& s = lines[k];
    const size_t p = lower(s).find(lower(label)) + label.size();
    auto tok = split_whitespace(s.substr(p));
    std::string key = label;
    while (!key.empty() && (key.back() == ':' || key.back() == '=')) key.pop_back();
    if (tok.empty()) fail(k, key, "missing value");
    auto v = parse_number(tok.front());
    if (!v) fail(k, key, "'" + tok.front() + "' is not a finite number");
    return *v;
  };
  auto last3 = [&](size_t k, const std::string& key) {
    auto tok = split_whitespace(lines[k]);
    if (tok.size() < 3) fail(k, key, "expected three numbers");
    Vec3 v;
    for (int c = 0; c < 3; ++c) {
      auto x = parse_number(tok[tok.size() - 3 + static_cast<size_t>(c)]);
      if (!x) fail(k, key, "'" + tok[tok.size() - 3 + static_cast<size_t>(c)] + "' is not a finite number");
      v(c) = *x;
    }
    return v;
  };
  WamitMmxBody* body = nullptr;
  std::string title;
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string& s = lines[k];
    const std::string ls = lower(s);
    auto tok = split_whitespace(s);
    if (tok.empty()) continue;
    if (ls.find("gravity:") != std::string::npos && ls.find("center") == std::string::npos) {
      d.gravity = after(k, "Gravity:");
      have_g = true;
    }
    if (ls.find("length scale:") != std::string::npos) {
      d.length_scale = after(k, "Length scale:");
      have_l = true;
      if (!(d.length_scale > 0)) fail(k, "Length scale", "must be > 0");
    }
    if (s.find("NBODY") != std::string::npos && s.find('=') != std::string::npos) {
      const double n = after(k, "=");
      if (!(n >= 1) || n != static_cast<double>(static_cast<long>(n))) fail(k, "NBODY", "must be an integer >= 1");
      d.nbody = static_cast<size_t>(n);
      d.bodies.assign(d.nbody, {});
      have_n = true;
      continue;
    }
    if (ls.find("body n =") != std::string::npos || ls.find("body n=") != std::string::npos) {
      if (!have_n) fail(k, "NBODY", "body listing before the NBODY line");
      const double b = after(k, "=");
      if (!(b >= 1) || b > static_cast<double>(d.nbody) || b != static_cast<double>(static_cast<long>(b)))
        fail(k, "N", "body number out of range 1.." + std::to_string(d.nbody));
      body = &d.bodies[static_cast<size_t>(b) - 1];
      continue;
    }
    if (ls.find("volumes") != std::string::npos && body) body->volumes = last3(k, "Volumes");
    if (ls.find("center of buoyancy") != std::string::npos && body) body->cob = last3(k, "Center of Buoyancy");
    if (ls.find("center of gravity") != std::string::npos && body) body->cog = last3(k, "Center of Gravity");
    if (ls.find("matrix") != std::string::npos) title = s;
    if (tok.size() >= 3 && tok[0] == "I" && tok[1] == "J") {
      if (!body) {
        if (d.nbody == 1) body = &d.bodies[0];
        else fail(k, "", "matrix listing outside a body section");
      }
      std::vector<std::string> names(tok.begin() + 2, tok.end());
      for (const auto& nm : names) {
        body->matrices[nm] = Mat6::Zero();
        body->titles[nm] = title;
      }
      size_t r = k + 1;
      for (; r < lines.size(); ++r) {
        auto rt = split_whitespace(lines[r]);
        if (rt.empty() || !is_integer(rt[0])) break;
        if (rt.size() != 2 + names.size())
          fail(r, "", "expected " + std::to_string(2 + names.size()) + " columns (I J + " +
                          std::to_string(names.size()) + " values), got " + std::to_string(rt.size()));
        long ij[2];
        for (int c = 0; c < 2; ++c) {
          if (!is_integer(rt[static_cast<size_t>(c)])) fail(r, c ? "J" : "I", "'" + rt[static_cast<size_t>(c)] + "' is not an integer");
          std::from_chars(rt[static_cast<size_t>(c)].data(), rt[static_cast<size_t>(c)].data() + rt[static_cast<size_t>(c)].size(), ij[c]);
          if (ij[c] < 1 || ij[c] > 6) fail(r, c ? "J" : "I", "index " + rt[static_cast<size_t>(c)] + " out of range 1..6");
        }
        for (size_t c = 0; c < names.size(); ++c) {
          auto v = parse_number(rt[2 + c]);
          if (!v) fail(r, names[c], "'" + rt[2 + c] + "' is not a finite number");
          body->matrices[names[c]](ij[0] - 1, ij[1] - 1) = *v;
        }
      }
      k = r - 1;
    }
  }
  const int last = static_cast<int>(lines.size());
  if (!have_g) throw InputError({path, last, "Gravity"}, "no 'Gravity:' line");
  if (!have_l) throw InputError({path, last, "Length scale"}, "no 'Length scale:' line");
  if (!have_n) throw InputError({path, last, "NBODY"}, "no 'NBODY =' line");
  return d;
}

void write_wamit_mmx(const std::string& path, const WamitMmx& d, const WamitWriteOptions& w) {
  detail::AtomicFile out(path);
  std::FILE* f = out.get();
  auto v3 = [&](const Vec3& v) {
    return detail::fmt(v(0), w.digits) + detail::fmt(v(1), w.digits) + detail::fmt(v(2), w.digits);
  };
  std::fprintf(f, "%s\n\n", detail::header_line(w, path).c_str());
  std::fprintf(f, " Gravity: %s   Length scale: %s\n\n", detail::fmt(d.gravity, w.digits).c_str(),
               detail::fmt(d.length_scale, w.digits).c_str());
  std::fprintf(f, " NBODY = %zu\n", d.nbody);
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    const WamitMmxBody& body = d.bodies[b];
    std::fprintf(f, "\n WAMIT  Ouputs for body N = %zu\n", b + 1);
    if (body.volumes) std::fprintf(f, " Volumes (VOLX,VOLY,VOLZ): %s\n", v3(*body.volumes).c_str());
    if (body.cob) std::fprintf(f, " Center of Buoyancy (Xb,Yb,Zb): %s\n", v3(*body.cob).c_str());
    if (body.cog) std::fprintf(f, " Center of Gravity:  (Xg,Yg,Zg) %s\n", v3(*body.cog).c_str());
    for (const auto& [name, m] : body.matrices) {
      auto t = body.titles.find(name);
      std::string title = t != body.titles.end() && !t->second.empty() ? t->second : " " + name + " matrix:";
      std::fprintf(f, "\n%s\n     I     J     %s\n", title.c_str(), name.c_str());
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) std::fprintf(f, " %5d %5d%s\n", i + 1, j + 1, detail::fmt(m(i, j), w.digits).c_str());
    }
  }
  out.commit();
}

}  // namespace coral::io
