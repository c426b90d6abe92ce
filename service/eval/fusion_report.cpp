// SPDX-License-Identifier: MIT
#include <bb/eval/fusion_report.h>

#include <bb/fusion/fusion.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sys/stat.h>

namespace bb::eval {

namespace {

struct Axis {
	const char *name, *unit;
	std::function<double(const FusionErrorSample &)> err, sig;
};

// One panel: the error (blue) and +-3 sigma (grey) over time.
void drawPanel(cv::Mat &img, cv::Rect box, const std::vector<FusionErrorSample> &s, const Axis &a)
{
	cv::rectangle(img, box, cv::Scalar(200, 200, 200), 1);
	// Full scale from the 99th percentile, so that the first seconds (large
	// initial sigma) do not flatten the rest; what is beyond is clipped.
	std::vector<double> mag;
	for (const FusionErrorSample &x : s) {
		const double e = a.err(x), g = a.sig ? 3 * a.sig(x) : 0;
		if (std::isfinite(e))
			mag.push_back(std::fabs(e));
		if (std::isfinite(g))
			mag.push_back(g);
	}
	std::sort(mag.begin(), mag.end());
	double lim = mag.empty() ? 1.0 : std::max(mag[(size_t)(0.99 * (mag.size() - 1))], 1e-9) * 1.2;
	const double t1 = s.empty() ? 1.0 : std::max(s.back().t_s, 1.0);
	auto X = [&](double t) { return box.x + (int)std::lround(t / t1 * (box.width - 1)); };
	// Errors are centred on zero; quantities that are never negative (pixel
	// distances, NEES) use the whole height from the bottom.
	bool nonneg = true;
	for (const FusionErrorSample &x : s)
		nonneg = nonneg && !(a.err(x) < 0);
	auto Y = [&](double v) {
		if (nonneg)
			return box.y + box.height - 2 - (int)std::lround(std::clamp(v / lim, 0.0, 1.0) * (box.height - 24));
		return box.y + box.height / 2 - (int)std::lround(std::clamp(v / lim, -1.0, 1.0) * (box.height / 2 - 2));
	};
	cv::line(img, {box.x, Y(0)}, {box.x + box.width - 1, Y(0)}, cv::Scalar(220, 220, 220), 1);
	std::vector<cv::Point> e, up, lo;
	for (const FusionErrorSample &x : s) {
		if (std::isfinite(a.err(x)))
			e.emplace_back(X(x.t_s), Y(a.err(x)));
		if (a.sig && std::isfinite(a.sig(x))) {
			up.emplace_back(X(x.t_s), Y(3 * a.sig(x)));
			lo.emplace_back(X(x.t_s), Y(-3 * a.sig(x)));
		}
	}
	cv::polylines(img, up, false, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
	cv::polylines(img, lo, false, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
	cv::polylines(img, e, false, cv::Scalar(180, 90, 20), 1, cv::LINE_AA);
	char label[128];
	std::snprintf(label, sizeof label, "%s [%s]%s   full scale %.3g (clipped)", a.name, a.unit,
		      a.sig ? "  blue: error, grey: +/-3 sigma" : "", lim);
	cv::putText(img, label, {box.x + 6, box.y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1,
		    cv::LINE_AA);
	std::snprintf(label, sizeof label, "%.0f s", t1);
	cv::putText(img, label, {box.x + box.width - 50, box.y + box.height - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
		    cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
}

int plot(const std::string &path, const std::vector<FusionErrorSample> &s, const std::vector<Axis> &axes)
{
	const int w = 1200, h = 220;
	cv::Mat img((int)axes.size() * h + 10, w, CV_8UC3, cv::Scalar(255, 255, 255));
	for (size_t i = 0; i < axes.size(); i++)
		drawPanel(img, cv::Rect(10, 5 + (int)i * h, w - 20, h - 10), s, axes[i]);
	return cv::imwrite(path, img) ? 0 : -EIO;
}

std::vector<double> pick(const std::vector<FusionErrorSample> &s, double from_s,
			 const std::function<double(const FusionErrorSample &)> &f)
{
	std::vector<double> v;
	for (const FusionErrorSample &x : s)
		if (x.t_s >= from_s && std::isfinite(f(x)))
			v.push_back(f(x));
	return v;
}

double mean(const std::vector<double> &v)
{
	double m = 0;
	for (double x : v)
		m += x;
	return v.empty() ? NAN : m / v.size();
}

} // namespace

int writeFusionReport(const std::string &dir, const FusionReplayResult &r, double settle_s, std::ostream &log)
{
	if (mkdir(dir.c_str(), 0755) < 0 && errno != EEXIST)
		return -errno;
	const auto &s = r.series;
	const std::vector<Axis> att = {
		{"roll error", "deg", [](auto &x) { return x.err_roll_deg; }, [](auto &x) { return x.sig_roll_deg; }},
		{"pitch error", "deg", [](auto &x) { return x.err_pitch_deg; }, [](auto &x) { return x.sig_pitch_deg; }},
		{"heading error", "deg", [](auto &x) { return x.err_heading_deg; }, [](auto &x) { return x.sig_heading_deg; }},
	};
	const std::vector<Axis> pos = {
		{"north error", "m", [](auto &x) { return x.err_n_m; }, [](auto &x) { return x.sig_n_m; }},
		{"east error", "m", [](auto &x) { return x.err_e_m; }, [](auto &x) { return x.sig_e_m; }},
		{"down error", "m", [](auto &x) { return x.err_d_m; }, [](auto &x) { return x.sig_d_m; }},
	};
	const std::vector<Axis> reg = {
		{"registration at 2 km (Table 7 point)", "px", [](auto &x) { return x.pix_2km; }, nullptr},
		{"attitude NEES (3 dof; 95% of chi2(3) below 7.8)", "-", [](auto &x) { return x.nees_att; }, nullptr},
		{"IMU position NEES (3 dof)", "-", [](auto &x) { return x.nees_pos; }, nullptr},
	};
	int ret = plot(dir + "/attitude.png", s, att);
	if (ret == 0)
		ret = plot(dir + "/position.png", s, pos);
	if (ret == 0)
		ret = plot(dir + "/registration.png", s, reg);
	if (ret < 0)
		return ret;

	{
		std::ofstream csv(dir + "/series.csv");
		csv << "t_s,err_roll_deg,err_pitch_deg,err_heading_deg,sig_roll_deg,sig_pitch_deg,sig_heading_deg,"
		       "err_n_m,err_e_m,err_d_m,sig_n_m,sig_e_m,sig_d_m,nees_att,nees_pos,pix_2km,mode,reasons\n";
		char line[512];
		for (const FusionErrorSample &x : s) {
			std::snprintf(line, sizeof line,
				      "%.2f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%d,%u\n",
				      x.t_s, x.err_roll_deg, x.err_pitch_deg, x.err_heading_deg, x.sig_roll_deg,
				      x.sig_pitch_deg, x.sig_heading_deg, x.err_n_m, x.err_e_m, x.err_d_m, x.sig_n_m,
				      x.sig_e_m, x.sig_d_m, x.nees_att, x.nees_pos, x.pix_2km, x.mode, x.reasons);
			csv << line;
		}
		if (!csv)
			return -EIO;
	}
	struct Row {
		const char *key;
		std::function<double(const FusionErrorSample &)> f;
	};
	const std::vector<Row> rows = {
		{"roll_deg", [](auto &x) { return x.err_roll_deg; }},
		{"pitch_deg", [](auto &x) { return x.err_pitch_deg; }},
		{"heading_deg", [](auto &x) { return x.err_heading_deg; }},
		{"horizontal_m", [](auto &x) { return std::hypot(x.err_n_m, x.err_e_m); }},
		{"down_m", [](auto &x) { return x.err_d_m; }},
		{"registration_2km_px", [](auto &x) { return x.pix_2km; }},
	};
	std::vector<double> reg_all, reg_settled;
	for (const RegistrationSample &g : r.registration) {
		reg_all.push_back(g.err_px);
		if (g.t_s >= settle_s)
			reg_settled.push_back(g.err_px);
	}
	const fusion::FusionStatus &st = r.status;

	std::ofstream js(dir + "/summary.json");
	std::ofstream md(dir + "/summary.md");
	if (!js || !md)
		return -EIO;
	js << "{\n  \"scenario\": \"" << r.scenario << "\",\n  \"settle_s\": " << settle_s << ",\n";
	md << "# Fusion against the simulator's truth: " << r.scenario << "\n\n"
	   << "Errors of the filter's output (poseAt at each truth time, as the renderer asks) at 10 Hz. "
	   << "'settled' excludes the first " << settle_s << " s (convergence from the initial uncertainty).\n\n"
	   << "| quantity | RMS | 95 % | max | RMS settled | 95 % settled | max settled |\n|---|---|---|---|---|---|---|\n";
	char buf[512];
	for (const Row &row : rows) {
		const ErrorStats a = errorStats(pick(s, 0, row.f)), b = errorStats(pick(s, settle_s, row.f));
		std::snprintf(buf, sizeof buf,
			      "  \"%s\": {\"rms\": %.6g, \"p95\": %.6g, \"max\": %.6g, \"settled_rms\": %.6g, "
			      "\"settled_p95\": %.6g, \"settled_max\": %.6g},\n",
			      row.key, a.rms, a.p95, a.max, b.rms, b.p95, b.max);
		js << buf;
		std::snprintf(buf, sizeof buf, "| %s | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g |\n", row.key, a.rms,
			      a.p95, a.max, b.rms, b.p95, b.max);
		md << buf;
	}
	// The camera's mounting, when the camera aided the filter (its sigma
	// is zero otherwise): the estimate against the simulator's.
	const bool mount = std::any_of(s.begin(), s.end(), [](auto &x) { return x.sig_mount_deg[2] > 0; });
	for (int k = 0; mount && k < 3; k++) {
		static const char *const keys[] = {"mounting_roll_deg", "mounting_pitch_deg", "mounting_yaw_deg"};
		const auto f = [k](const FusionErrorSample &x) { return x.err_mount_deg[k]; };
		const ErrorStats a = errorStats(pick(s, 0, f)), b = errorStats(pick(s, settle_s, f));
		std::snprintf(buf, sizeof buf,
			      "  \"%s\": {\"rms\": %.6g, \"max\": %.6g, \"settled_rms\": %.6g, \"settled_max\": %.6g},\n",
			      keys[k], a.rms, a.max, b.rms, b.max);
		js << buf;
		std::snprintf(buf, sizeof buf, "| %s | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g |\n", keys[k], a.rms, a.p95,
			      a.max, b.rms, b.p95, b.max);
		md << buf;
	}
	const ErrorStats ra = errorStats(reg_all), rs = errorStats(reg_settled);
	std::snprintf(buf, sizeof buf,
		      "  \"registration_buoys_px\": {\"rms\": %.6g, \"p95\": %.6g, \"max\": %.6g, \"n\": %zu, "
		      "\"settled_rms\": %.6g, \"settled_max\": %.6g},\n",
		      ra.rms, ra.p95, ra.max, ra.n, rs.rms, rs.max);
	js << buf;
	std::snprintf(buf, sizeof buf, "| registration_buoys_px (%zu buoy-frames) | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g |\n",
		      ra.n, ra.rms, ra.p95, ra.max, rs.rms, rs.p95, rs.max);
	md << buf;
	const double na = mean(pick(s, settle_s, [](auto &x) { return x.nees_att; }));
	const double np = mean(pick(s, settle_s, [](auto &x) { return x.nees_pos; }));
	std::snprintf(buf, sizeof buf,
		      "  \"nees_attitude_mean\": %.4g,\n  \"nees_position_mean\": %.4g,\n"
		      "  \"imu_samples\": %llu, \"gnss_fixes\": %llu, \"headings\": %llu,\n"
		      "  \"gnss\": {\"fused\": %llu, \"rejected\": %llu, \"late\": %llu, \"frozen\": %llu, \"resets\": %llu},\n"
		      "  \"heading\": {\"fused\": %llu, \"rejected\": %llu, \"late\": %llu, \"frozen\": %llu},\n"
		      "  \"imu_gaps\": %llu, \"final_mode\": \"%s\", \"final_reasons\": \"%s\"\n}\n",
		      na, np, (unsigned long long)r.imu_samples, (unsigned long long)r.gnss_fixes,
		      (unsigned long long)r.headings, (unsigned long long)st.gnss.fused,
		      (unsigned long long)st.gnss.rejected, (unsigned long long)st.gnss.late,
		      (unsigned long long)st.gnss.frozen, (unsigned long long)st.gnss_resets,
		      (unsigned long long)st.heading.fused, (unsigned long long)st.heading.rejected,
		      (unsigned long long)st.heading.late, (unsigned long long)st.heading.frozen,
		      (unsigned long long)st.imu_gaps, fusion::modeName(st.mode), fusion::reasonsText(st.reasons).c_str());
	js << buf;
	std::snprintf(buf, sizeof buf,
		      "\nMean NEES after settling: attitude %.3g, position %.3g (3 degrees of freedom: a consistent "
		      "filter averages 3).\n\nInputs: %llu IMU samples, %llu GNSS fixes (%llu fused, %llu rejected, "
		      "%llu late, %llu frozen, %llu resets), %llu headings (%llu fused, %llu rejected, %llu frozen); "
		      "%llu IMU gaps. Final status: %s %s.\n\n![attitude](attitude.png)\n\n![position](position.png)\n\n"
		      "![registration](registration.png)\n",
		      na, np, (unsigned long long)r.imu_samples, (unsigned long long)r.gnss_fixes,
		      (unsigned long long)st.gnss.fused, (unsigned long long)st.gnss.rejected,
		      (unsigned long long)st.gnss.late, (unsigned long long)st.gnss.frozen,
		      (unsigned long long)st.gnss_resets, (unsigned long long)r.headings,
		      (unsigned long long)st.heading.fused, (unsigned long long)st.heading.rejected,
		      (unsigned long long)st.heading.frozen, (unsigned long long)st.imu_gaps, fusion::modeName(st.mode),
		      fusion::reasonsText(st.reasons).c_str());
	md << buf;
	log << "fusion report: " << dir << "/summary.md\n";
	return 0;
}

} // namespace bb::eval
