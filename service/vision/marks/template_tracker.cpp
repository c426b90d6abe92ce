// SPDX-License-Identifier: MIT
#include <bb/vision/template_tracker.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace bb::vision {

namespace {

bool paramsValid(const TrackerParams &p)
{
	return p.search_margin > 0 && p.min_margin_px >= 1 && p.max_margin_px >= p.min_margin_px &&
	       p.min_score > -1 && p.min_score < 1 && p.lost_after >= 1 && p.grabcut_every >= 1 &&
	       p.grabcut_phase >= 0 && p.grabcut_phase < 1000000 && p.grabcut_iterations >= 1 &&
	       p.grabcut_margin > 0 && p.grabcut_max_px >= 64 && p.fifo_len >= 2 && p.max_count_cv > 0 &&
	       p.max_offset_std_px > 0 && p.min_foreground >= 0 && p.min_foreground <= 1 &&
	       p.update_min_score >= p.min_score && p.update_min_score <= 1;
}

bool sizeValid(const uint8_t *rgb, int w, int h)
{
	return rgb && w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

} // namespace

int TemplateTracker::start(const uint8_t *rgb, int width_px, int height_px, const cv::Rect &box_px)
{
	if (!sizeValid(rgb, width_px, height_px) || !paramsValid(p_) || box_px.width < 3 || box_px.height < 3 ||
	    (box_px & cv::Rect(0, 0, width_px, height_px)) != box_px)
		return -EINVAL;
	const cv::Mat img(height_px, width_px, CV_8UC3, const_cast<uint8_t *>(rgb));
	templ_ = img(box_px).clone();
	w_ = width_px;
	h_ = height_px;
	u_ = box_px.x + 0.5f * (box_px.width - 1);
	v_ = box_px.y + 0.5f * (box_px.height - 1);
	bad_ = frame_ = updates_ = 0;
	fifo_.clear();
	started_ = true;
	lost_ = false;
	return 0;
}

bool TemplateTracker::stable() const
{
	if ((int)fifo_.size() < p_.fifo_len)
		return false;
	double mc = 0, mu = 0, mv = 0;
	for (const FifoEntry &e : fifo_)
		mc += e.count, mu += e.du, mv += e.dv;
	const double n = (double)fifo_.size();
	mc /= n, mu /= n, mv /= n;
	double vc = 0, vo = 0;
	for (const FifoEntry &e : fifo_) {
		vc += (e.count - mc) * (e.count - mc);
		vo += (e.du - mu) * (e.du - mu) + (e.dv - mv) * (e.dv - mv);
	}
	return mc > 0 && std::sqrt(vc / n) <= p_.max_count_cv * mc && std::sqrt(vo / n) <= p_.max_offset_std_px;
}

int TemplateTracker::update(const uint8_t *rgb, int width_px, int height_px, const float *predicted_uv,
			    TrackStep *step)
{
	if (!step || !sizeValid(rgb, width_px, height_px))
		return -EINVAL;
	if (!started_ || lost_)
		return -ENODATA;
	if (width_px != w_ || height_px != h_ || (predicted_uv && (!std::isfinite(predicted_uv[0]) ||
								  !std::isfinite(predicted_uv[1]))))
		return -EINVAL;
	*step = TrackStep{};
	const cv::Mat img(height_px, width_px, CV_8UC3, const_cast<uint8_t *>(rgb));
	const float cu = predicted_uv ? predicted_uv[0] : u_, cv_ = predicted_uv ? predicted_uv[1] : v_;
	const int tw = templ_.cols, th = templ_.rows;
	const int mx = std::clamp((int)std::lround(p_.search_margin * tw), p_.min_margin_px, p_.max_margin_px);
	const int my = std::clamp((int)std::lround(p_.search_margin * th), p_.min_margin_px, p_.max_margin_px);
	const cv::Rect frame(0, 0, width_px, height_px);
	const cv::Rect win = cv::Rect((int)std::lround(cu - 0.5f * (tw - 1)) - mx,
				      (int)std::lround(cv_ - 0.5f * (th - 1)) - my,
				      tw + 2 * mx, th + 2 * my) &
			     frame;
	frame_++;
	if (win.width >= tw && win.height >= th) {
		cv::Mat score;
		cv::matchTemplate(img(win), templ_, score, cv::TM_CCOEFF_NORMED);
		double best;
		cv::Point at;
		cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
		step->score = std::isfinite(best) ? (float)best : 0.0f;
		step->box_px = cv::Rect(win.x + at.x, win.y + at.y, tw, th);
		step->u_px = step->box_px.x + 0.5f * (tw - 1);
		step->v_px = step->box_px.y + 0.5f * (th - 1);
	}
	step->found = step->score >= p_.min_score;
	if (!step->found) {
		// A bad frame does not feed the FIFO and breaks its run: the
		// template may not be updated from a half-occluded view.
		fifo_.clear();
		if (++bad_ >= p_.lost_after)
			lost_ = true;
		return 0;
	}
	bad_ = 0;
	u_ = step->u_px;
	v_ = step->v_px;
	if ((frame_ + p_.grabcut_phase) % p_.grabcut_every != 0)
		return 0;

	// GrabCut on the found box and a ring around it (background).
	const int gx = std::max(2, (int)std::lround(p_.grabcut_margin * tw)),
		  gy = std::max(2, (int)std::lround(p_.grabcut_margin * th));
	const cv::Rect roi = cv::Rect(step->box_px.x - gx, step->box_px.y - gy, tw + 2 * gx, th + 2 * gy) & frame;
	const cv::Rect inner = step->box_px & roi;
	if (inner.area() == 0 || inner.area() == roi.area())
		return 0;
	// Shrunk when big: GrabCut's cost grows with the pixels, its answer
	// (a count and a centroid) does not need them all.
	const double f = std::min(1.0, std::sqrt((double)p_.grabcut_max_px / roi.area()));
	cv::Mat patch = img(roi);
	if (f < 1)
		cv::resize(img(roi), patch, cv::Size(), f, f, cv::INTER_AREA);
	cv::Mat mask(patch.size(), CV_8UC1, cv::Scalar(cv::GC_BGD));
	const cv::Rect in_f = cv::Rect((int)std::floor((inner.x - roi.x) * f), (int)std::floor((inner.y - roi.y) * f),
				       (int)std::ceil(inner.width * f), (int)std::ceil(inner.height * f)) &
			      cv::Rect(0, 0, patch.cols, patch.rows);
	mask(in_f).setTo(cv::GC_PR_FGD);
	cv::Mat bgd, fgd;
	cv::grabCut(patch, mask, cv::Rect(), bgd, fgd, p_.grabcut_iterations, cv::GC_INIT_WITH_MASK);
	step->grabcut_ran = true;
	double nf = 0, su = 0, sv = 0; // in the shrunk patch
	for (int y = 0; y < mask.rows; y++) {
		const uint8_t *m = mask.ptr<uint8_t>(y);
		for (int x = 0; x < mask.cols; x++)
			if (m[x] == cv::GC_FGD || m[x] == cv::GC_PR_FGD)
				nf++, su += x, sv += y;
	}
	const double n = nf / (f * f);
	step->foreground_px = (int)std::lround(n);
	// The foreground centroid in full pixels, from the box centre.
	const float du = nf > 0 ? (float)((su / nf + 0.5) / f - 0.5) - (step->u_px - roi.x) : 0.0f;
	const float dv = nf > 0 ? (float)((sv / nf + 0.5) / f - 0.5) - (step->v_px - roi.y) : 0.0f;
	fifo_.push_back({(float)n, du, dv});
	while ((int)fifo_.size() > p_.fifo_len)
		fifo_.pop_front();
	if (stable() && n >= p_.min_foreground * tw * th && step->score >= p_.update_min_score) {
		templ_ = img(step->box_px).clone();
		step->template_updated = true;
		updates_++;
	}
	return 0;
}

} // namespace bb::vision
