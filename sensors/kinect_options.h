#pragma once
// Parameters of the Kinect v1 model (sensors/README.md explains the model). Every default
// cites where it comes from; Validate() rejects bad values once, naming the field.

#include <string>

#include "scenes/option_table.h"
#include "sensors/pinhole.h"
#include "sensors/sensor_channels.h"

namespace etasim {

struct KinectOptions {
  // --- Geometry ----------------------------------------------------------------------------
  /** IR camera intrinsics: 640x480, f = 580 px (Khoshelham & Elberink 2012 calibrated
      f = 585.6 px; Smisek et al. 2011 580.6 px), principal point at the centre. */
  PinholeIntrinsics intrinsics{};
  /** Projector-camera baseline along +x of the IR camera, m (Khoshelham & Elberink 2012). */
  double baseline = 0.075;
  /** Closest and farthest reported depth, m (Microsoft Kinect for Windows spec: 0.8-4.0 m
      default range; readings exist to ~6 m but degrade, seed 000/001). */
  double min_range = 0.8;
  double max_range = 4.0;

  // --- Disparity -----------------------------------------------------------------------------
  /** Sub-pixel steps of the disparity: 8, i.e. 1/8 px (Khoshelham & Elberink 2012;
      Konolige & Mihelich, ROS kinect_calibration): output depths lie on that ladder. */
  int subpixel_steps = 8;
  /** Axial noise from Nguyen, Izadi & Lovell 2012 (3DIMPVT), eq. 4:
      sigma_z = a + b (z - c)^2 + d / sqrt(z) * theta^2 / (pi/2 - theta)^2 (m), converted to
      disparity and net of quantisation, so the measured sigma of the output matches it. */
  double nguyen_a = 0.0012;
  double nguyen_b = 0.0019;
  double nguyen_c = 0.4;
  double nguyen_d = 0.0001;
  /** Spatial correlation of the disparity noise: a lattice of this spacing (px), bilinearly
      interpolated, carries `correlated_fraction` of the variance (the 9x9 matching window
      correlates neighbouring estimates). */
  int correlation_px = 4;
  double correlated_fraction = 0.7;

  // --- Matching window -----------------------------------------------------------------------
  /** Correlation window of the speckle matcher, px (9x9: Konolige & Mihelich). */
  int window_px = 9;
  /** Disparity spread inside the window (px) above which the window straddles an edge. */
  double edge_jump_px = 1.5;
  /** Fraction of valid pixels a window needs, else the pixel drops out (too few dots). */
  double min_window_fill = 0.4;

  // --- Signal and sunlight --------------------------------------------------------------------
  /** Returned speckle signal for reflectance 1, normal incidence, 1 m, in electrons per
      window: S = signal_1m * rho * cos(theta) / r^2 (Lambertian return of a point projector).
      Calibrated so a 0.45 grey floor seen from 1 m height stays valid to ~4 m indoors. */
  double signal_1m = 10000.0;
  /** Read noise, electrons. */
  double read_noise = 5.0;
  /** Ambient electrons per (W/m^2 of sun on the surface) per unit reflectance: sunlight in
      the 830 nm band through the band-pass filter. Calibrated so sunlit floor beyond ~3 m
      vanishes at full sun (~1000 W/m^2) and survives close by, as the seeds report. */
  double sun_gain = 10.0;
  /** Relative spread of the returned dot energy inside a window (speckle statistics). */
  double speckle_sigma = 0.3;
  /** A pixel survives where S / sqrt(read^2 + S + A) >= snr_threshold. */
  double snr_threshold = 4.0;
  /** Below this SNR disparity noise grows as snr_reference / SNR. */
  double snr_reference = 8.0;
  /** Grazing incidence: the projected dots stretch by 1/cos(theta) and the 9x9 correlation
      stops matching. Pixels keep their reading with probability 1 up to `grazing_start` and
      0 beyond `grazing_end` (smoothstep between), rad: 75 and 88 deg. Nguyen et al. 2012's
      axial noise diverges towards 90 deg; a belt-worn Kinect still reads the floor 4 m ahead
      (incidence 76 deg at 1 m height), which seed 000's ground detection relies on. */
  double grazing_start = 1.3090;
  double grazing_end = 1.5359;
  /** Angular width of the specular lobe of glossy surfaces, rad. */
  double specular_lobe = 0.15;
  /** Specular washout: where a glossy surface's mirror lobe returns more than this many times
      its diffuse signal (projector and camera are 7.5 cm apart, so the mirror angle is near-
      normal incidence), the reflected pattern saturates the IR camera and the dots cannot be
      matched; the reading drops with probability rising from 0 at this ratio to 1 at twice it
      (smoothstep). The effect: Kinect v1 loses depth on specular surfaces (Sarbolandi, Lefloch
      & Kolb 2015, CVIU 139:1-20, arXiv:1505.05459; Kadambi, Bhandari & Raskar 2014, in
      Computer Vision and Machine Learning with RGB-D Sensors, doi:10.1007/978-3-319-08651-4_1).
      The ratio 3 is chosen, not measured: it spares every material up to brushed steel
      (glossiness 0.6: ratio 1.5 at normal incidence) and washes out polished floors (0.85). */
  double specular_washout = 3.0;

  // --- Other channels ------------------------------------------------------------------------
  bool render_ir = true;
  bool render_rgb = true;
  bool render_player = true;
  /** Player mask: people farther than this are not segmented (SDK tracking range, m). */
  double player_max_range = 4.0;
  /** Player mask: probability of losing a boundary pixel of a person. */
  double player_edge_miss = 0.5;
  /** Player mask: people with fewer pixels than this (at 640x480) are not reported. */
  int player_min_pixels = 600;
  /** Accelerometer white noise, m/s^2 (Kinect v1 accelerometer: ~1 degree accuracy). */
  double accel_noise = 0.03;

  /// Throws std::invalid_argument listing every bad field with its value.
  void Validate() const;

  // --- What sensors/sensor_registry.cpp asks of every model's options ----------------------
  static constexpr const char* kModel = "kinect_v1";
  /// The keys a user sets under `device.sensor` for this model, declared once.
  static const OptionTable<KinectOptions>& Table();
  SensorChannels Channels() const {
    return {.depth = true,
            .ir = render_ir,
            .rgb = render_rgb,
            .player = render_player,
            .stereo = false};
  }
  /// Renders only the channels `needed` asks for (depth always).
  void KeepOnly(const SensorChannels& needed) {
    render_ir = needed.ir, render_rgb = needed.rgb, render_player = needed.player;
  }
  /// What trials render: the 320x240 mode unless `full` (the trial's --full-resolution).
  KinectOptions AtTrialResolution(bool full) const { return full ? *this : Qvga(); }

  /// The device's 320x240 depth mode: the same optics and disparity ladder (the 1/8 px steps of
  /// the VGA disparity are 1/16 px here), windows and correlation scaled by half.
  KinectOptions Qvga() const;
};

}  // namespace etasim
