// SPDX-License-Identifier: MIT
// The points file of `calibrate extrinsics`: group,name,x,y,z,u,v per line.
#include <bb/vision/calib_extrinsics.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace bb::vision {

namespace {

constexpr size_t kMaxPoints = 10000;
constexpr size_t kMaxName = 64;

std::string trim(std::string_view s)
{
	size_t b = 0, e = s.size();
	while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r'))
		b++;
	while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r'))
		e--;
	return std::string(s.substr(b, e - b));
}

bool number(const std::string &s, double limit, double *out)
{
	if (s.empty())
		return false;
	char *end = nullptr;
	errno = 0;
	const double v = std::strtod(s.c_str(), &end);
	if (*end != '\0' || errno == ERANGE || !std::isfinite(v) || std::fabs(v) > limit)
		return false;
	*out = v;
	return true;
}

} // namespace

int parsePointsCsv(std::string_view text, const std::string &file, std::vector<PointGroup> *groups,
		   std::vector<std::string> *errors)
{
	groups->clear();
	size_t pos = 0, total = 0;
	int line = 0;
	bool bad = false;
	auto fail = [&](const std::string &why) {
		errors->push_back(file + ":" + std::to_string(line) + ": " + why);
		bad = true;
	};
	while (pos < text.size()) {
		size_t nl = text.find('\n', pos);
		if (nl == std::string_view::npos)
			nl = text.size();
		std::string_view raw = text.substr(pos, nl - pos);
		pos = nl + 1;
		line++;
		const size_t hash = raw.find('#');
		const std::string s = trim(raw.substr(0, hash));
		if (s.empty() || (line == 1 && s.rfind("group,", 0) == 0))
			continue;
		std::vector<std::string> f;
		for (size_t b = 0;;) {
			const size_t c = s.find(',', b);
			f.push_back(trim(std::string_view(s).substr(b, c == std::string::npos ? std::string::npos : c - b)));
			if (c == std::string::npos)
				break;
			b = c + 1;
		}
		if (f.size() != 7) {
			fail(std::to_string(f.size()) + " fields, expected 7: group,name,x_s_m,y_s_m,z_s_m,u_px,v_px");
			continue;
		}
		if (f[0].empty() || f[1].empty() || f[0].size() > kMaxName || f[1].size() > kMaxName) {
			fail("group and point names must be 1 to 64 characters");
			continue;
		}
		ShipPoint p;
		p.name = f[1];
		p.line = line;
		static const char *kField[] = {"x_s_m", "y_s_m", "z_s_m", "u_px", "v_px"};
		double v[5];
		bool ok = true;
		for (int k = 0; k < 5 && ok; k++)
			if (!number(f[size_t(k + 2)], k < 3 ? 10000.0 : 100000.0, &v[k])) {
				fail(std::string(kField[k]) + ": '" + f[size_t(k + 2)] + "' is not a number in range (" +
				     (k < 3 ? "+-10000 m)" : "+-100000 px)"));
				ok = false;
			}
		if (!ok)
			continue;
		if (++total > kMaxPoints) {
			errors->push_back(file + ": more than 10000 points");
			return -ERANGE;
		}
		p.p_s_m = Eigen::Vector3d(v[0], v[1], v[2]);
		p.uv_px = Eigen::Vector2d(v[3], v[4]);
		PointGroup *g = nullptr;
		for (PointGroup &o : *groups)
			if (o.name == f[0])
				g = &o;
		if (!g) {
			groups->push_back(PointGroup{f[0], {}});
			g = &groups->back();
		}
		bool dup = false;
		for (const ShipPoint &o : g->points)
			dup |= o.name == p.name;
		if (dup) {
			fail("point '" + p.name + "' appears twice in group '" + g->name + "'");
			continue;
		}
		g->points.push_back(std::move(p));
	}
	return bad ? -EPROTO : 0;
}

} // namespace bb::vision
