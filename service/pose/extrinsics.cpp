// SPDX-License-Identifier: MIT
// From the IMU's state to the ship's and the camera's pose.
#include <bb/pose/extrinsics.h>

#include <bb/core/frames.h>
#include <bb/core/geodesy.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bb::pose {

void applyCamera(const Extrinsics &k, PoseEstimate *e)
{
	e->R_e_c = e->R_e_s * k.R_s_c;
	e->p_e_ec_m = e->p_e_es_m + e->R_e_s * k.p_s_sc_m;
}

PoseEstimate poseFromSample(const PoseSample &x, const Extrinsics &k)
{
	PoseEstimate e;
	e.valid = true;
	e.has_tilt = true;
	e.t_ns = x.t_ns;
	e.R_e_s = x.R_e_i * k.R_i_s;
	e.p_e_es_m = x.p_e_ei_m - e.R_e_s * k.p_s_si_m;
	e.v_e_es_m_s = x.v_e_ei_m_s;
	applyCamera(k, &e);
	const Geodetic g = ecefToGeodetic(x.p_e_ei_m);
	const Eigen::Matrix3d R_e_n = rotationEcefFromNed(g.lat_deg, g.lon_deg);
	const Eigen::Matrix3d R_n_b = R_e_n.transpose() * e.R_e_s * rotationShipFromBody();
	const EulerZyx eu = eulerZyxFromRotation(R_n_b);
	e.roll_deg = rad2deg(eu.roll_rad);
	e.pitch_deg = rad2deg(eu.pitch_rad);
	e.heading_deg = rad2deg(wrapTwoPi(eu.yaw_rad));
	e.P_att_e = x.P.block<3, 3>(kPoseAtt, kPoseAtt);
	e.P_pos_e = x.P.block<3, 3>(kPosePos, kPosePos);
	const Eigen::Matrix3d Pa = R_e_n.transpose() * e.P_att_e * R_e_n;
	const Eigen::Matrix3d Pp = R_e_n.transpose() * e.P_pos_e * R_e_n;
	for (int j = 0; j < 3; j++) {
		e.sigma_att_ned_deg(j) = rad2deg(std::sqrt(std::max(Pa(j, j), 0.0)));
		e.sigma_pos_ned_m(j) = std::sqrt(std::max(Pp(j, j), 0.0));
	}
	return e;
}

} // namespace bb::pose
