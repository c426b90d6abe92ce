// SPDX-License-Identifier: MIT
// One envelope cell: simulate it over seeds (no frames: the sensors and the
// truth, which is what the filter and the registration need) and measure
// each run through the box's replay path (evaluateRecording); then the
// figures of the cell over all its runs.
#include <bb/eval/envelope.h>

#include <bb/log/mcap_reader.h>
#include <bb/sim/scenario.h>
#include <bb/sim/simulator.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <map>
#include <sstream>
#include <unistd.h>

namespace bb::eval {

int runEnvelopeCell(const EnvelopeCell &cell, int seed_index, const std::string &tmp_path, FusionReplayResult *out,
		    std::string *why)
{
	sim::Scenario s;
	std::vector<ConfigError> errors;
	if (sim::loadScenarioString(cell.scenario_yaml, cell.name, s, errors) < 0) {
		*why = errors.empty() ? "invalid scenario" : errors[0].format();
		return -EINVAL;
	}
	// Another realisation of every noise process; seed index 0 is the
	// scenario's own seed.
	s.seed += (uint64_t)seed_index;
	sim::SimOptions o;
	o.out_path = tmp_path;
	o.scenario_text = cell.scenario_yaml;
	o.scenario_path = cell.name;
	o.render = false;
	sim::SimStats st;
	std::ostringstream log;
	int ret = sim::runSimulation(s, o, &st, log);
	if (ret < 0) {
		*why = "sim: " + log.str();
		unlink(tmp_path.c_str());
		return ret;
	}
	mcap::Reader reader;
	ret = reader.open(tmp_path);
	if (ret == 0)
		ret = evaluateRecording(reader, out, why);
	else
		*why = "cannot read the simulated recording";
	unlink(tmp_path.c_str());
	return ret;
}

void neesBounds(int dof, int n, double *lo, double *hi)
{
	// chi-square(k) quantiles by Wilson-Hilferty (0.3 % at k = 30).
	const double k = (double)dof * n, z = 1.959964;
	auto q = [k](double zz) { return k * std::pow(1 - 2 / (9 * k) + zz * std::sqrt(2 / (9 * k)), 3); };
	*lo = q(-z) / n;
	*hi = q(z) / n;
}

namespace {

struct AxisAcc {
	double sum2 = 0, max = 0;
	size_t n = 0, out = 0;
	void add(double err, double sig)
	{
		if (!std::isfinite(err))
			return;
		sum2 += err * err;
		max = std::max(max, std::fabs(err));
		n++;
		if (!(std::fabs(err) <= 3 * sig))
			out++;
	}
	AxisFigures figures() const
	{
		AxisFigures f;
		f.n = n;
		if (n) {
			f.rms = std::sqrt(sum2 / n);
			f.max = max;
			f.out_3sigma = (double)out / n;
		}
		return f;
	}
};

} // namespace

CellFigures cellFigures(const EnvelopeCell &cell, const std::vector<FusionReplayResult> &runs, double settle_s)
{
	CellFigures c;
	c.name = cell.name;
	c.what = cell.what;
	c.seeds = (int)runs.size();
	AxisAcc roll, pitch, heading, north, east, down;
	double h2 = 0, hmax = 0, first_sum = 0;
	size_t hn = 0;
	uint64_t fused = 0, valid = 0;
	// NEES by time (0.1 s bins): summed over runs, for the run average.
	std::map<long, std::pair<double, int>> att_t, pos_t;
	std::vector<double> reg2, regb;
	for (const FusionReplayResult &r : runs) {
		if (!r.series.empty())
			first_sum += r.series.front().t_s;
		for (const FusionErrorSample &x : r.series) {
			roll.add(x.err_roll_deg, x.sig_roll_deg);
			pitch.add(x.err_pitch_deg, x.sig_pitch_deg);
			heading.add(x.err_heading_deg, x.sig_heading_deg);
			north.add(x.err_n_m, x.sig_n_m);
			east.add(x.err_e_m, x.sig_e_m);
			down.add(x.err_d_m, x.sig_d_m);
			const double h = std::hypot(x.err_n_m, x.err_e_m);
			h2 += h * h;
			hmax = std::max(hmax, h);
			hn++;
			const long k = std::lround(x.t_s * 10);
			if (std::isfinite(x.nees_att)) {
				att_t[k].first += x.nees_att;
				att_t[k].second++;
			}
			if (std::isfinite(x.nees_pos)) {
				pos_t[k].first += x.nees_pos;
				pos_t[k].second++;
			}
			if (x.t_s >= settle_s && std::isfinite(x.pix_2km))
				reg2.push_back(x.pix_2km);
			if (cell.outage_end_s >= 0 && std::fabs(x.t_s - cell.outage_end_s) < 0.05) {
				c.outage_end_horizontal_m = std::max(c.outage_end_horizontal_m, h);
				c.outage_end_sigma_m = std::max(c.outage_end_sigma_m, std::hypot(x.sig_n_m, x.sig_e_m));
			}
		}
		for (const RegistrationSample &g : r.registration)
			if (g.t_s >= settle_s)
				regb.push_back(g.err_px);
		fused += r.status.gnss.fused;
		valid += r.status.gnss.received - r.status.gnss.invalid;
	}
	c.roll = roll.figures();
	c.pitch = pitch.figures();
	c.heading = heading.figures();
	c.north = north.figures();
	c.east = east.figures();
	c.down = down.figures();
	c.horizontal_rms_m = hn ? std::sqrt(h2 / hn) : 0;
	c.horizontal_max_m = hmax;
	c.first_drawn_s = runs.empty() ? 0 : first_sum / runs.size();
	c.gnss_fused_share = valid ? (double)fused / valid : 0;
	neesBounds(3, c.seeds, &c.nees_lo, &c.nees_hi);
	// Mean NEES over all runs and times, and the share of times at which
	// the average over the runs lies inside the bounds of that average
	// (only times every run has).
	auto nees = [&](const std::map<long, std::pair<double, int>> &m, double *mean, double *inside) {
		double sum = 0;
		size_t n = 0, in = 0, t = 0;
		for (const auto &kv : m) {
			sum += kv.second.first;
			n += kv.second.second;
			if (kv.second.second == c.seeds) {
				const double a = kv.second.first / c.seeds;
				t++;
				in += a >= c.nees_lo && a <= c.nees_hi;
			}
		}
		*mean = n ? sum / n : NAN;
		*inside = t ? (double)in / t : NAN;
	};
	nees(att_t, &c.nees_att, &c.nees_att_in_bounds);
	nees(pos_t, &c.nees_pos, &c.nees_pos_in_bounds);
	const ErrorStats s2 = errorStats(reg2), sb = errorStats(regb);
	c.reg_2km_rms_px = s2.rms;
	c.reg_2km_max_px = s2.max;
	c.reg_buoys_rms_px = sb.rms;
	c.reg_buoys_max_px = sb.max;
	c.reg_buoys_n = sb.n;
	return c;
}

bool CellFigures::honest() const
{
	return failures().empty();
}

std::string CellFigures::failures() const
{
	std::ostringstream f;
	auto sep = [&f] {
		if (f.tellp() > 0)
			f << "; ";
	};
	if (failed_runs) {
		sep();
		f << failed_runs << " runs failed (" << first_failure << ")";
	}
	const std::pair<const char *, const AxisFigures *> axes[] = {{"roll", &roll},   {"pitch", &pitch},
								     {"heading", &heading}, {"north", &north},
								     {"east", &east},   {"down", &down}};
	for (const auto &a : axes) {
		if (a.second->out_3sigma > 0.01) {
			sep();
			char b[96];
			std::snprintf(b, sizeof b, "%s %.1f %% outside 3 sigma", a.first, 100 * a.second->out_3sigma);
			f << b;
		}
	}
	auto bound = [&](const char *what, double v) {
		if (std::isfinite(v) && (v < nees_lo || v > nees_hi)) {
			sep();
			char b[96];
			std::snprintf(b, sizeof b, "%s NEES %.2f outside [%.2f, %.2f]", what, v, nees_lo, nees_hi);
			f << b;
		}
	};
	bound("attitude", nees_att);
	bound("position", nees_pos);
	return f.str();
}

} // namespace bb::eval
