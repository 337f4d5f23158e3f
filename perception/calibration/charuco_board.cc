#include "tracepick/perception/calibration/charuco_board.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tracepick::perception {
namespace {

[[noreturn]] void Bad(const std::string& what) { throw std::invalid_argument("CharucoBoardSpec: " + what); }

cv::Ptr<cv::aruco::CharucoBoard> MakeBoard(const CharucoBoardSpec& spec) {
  spec.Validate();
  const auto dictionary =
      cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(spec.dictionary));
  return cv::aruco::CharucoBoard::create(spec.squares_x, spec.squares_y, static_cast<float>(spec.square_length),
                                         static_cast<float>(spec.marker_length), dictionary);
}

Eigen::Vector3d ToEigen(const cv::Point3f& p) { return {p.x, p.y, p.z}; }

// Two triangles of the quad a-b-c-d (in order around it), wound so their normal is `n`.
void AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
             const Eigen::Vector3d& n, TriangleMesh* mesh) {
  const int i = static_cast<int>(mesh->vertices.size());
  mesh->vertices.insert(mesh->vertices.end(), {a, b, c, d});
  if ((b - a).cross(c - a).dot(n) >= 0.0) {
    mesh->triangles.emplace_back(i, i + 1, i + 2);
    mesh->triangles.emplace_back(i, i + 2, i + 3);
  } else {
    mesh->triangles.emplace_back(i, i + 2, i + 1);
    mesh->triangles.emplace_back(i, i + 3, i + 2);
  }
}

}  // namespace

void CharucoBoardSpec::Validate() const {
  if (squares_x < 3 || squares_y < 3) {
    Bad("needs at least 3 x 3 squares, got squares_x = " + std::to_string(squares_x) +
        ", squares_y = " + std::to_string(squares_y));
  }
  if (squares_y % 2 == 0) {
    Bad("squares_y = " + std::to_string(squares_y) +
        " is even: OpenCV 4.6 changed the layout of even-row ChArUco boards (use an odd row count)");
  }
  if (!(square_length > 0.0) || !std::isfinite(square_length)) Bad("square_length must be positive, got " + std::to_string(square_length));
  if (!(marker_length > 0.0) || !(marker_length < square_length)) {
    Bad("marker_length must be in (0, square_length = " + std::to_string(square_length) + "), got " +
        std::to_string(marker_length));
  }
  if (dictionary < 0 || dictionary > cv::aruco::DICT_ARUCO_ORIGINAL) Bad("unknown dictionary " + std::to_string(dictionary));
  const int needed = (squares_x * squares_y) / 2;
  const int available = cv::aruco::getPredefinedDictionary(dictionary)->bytesList.rows;
  if (available < needed) {
    Bad("dictionary " + std::to_string(dictionary) + " has " + std::to_string(available) + " markers, the board needs " +
        std::to_string(needed));
  }
}

CharucoBoardMeshes BuildCharucoBoardMeshes(const CharucoBoardSpec& spec, double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin)) throw std::invalid_argument("BuildCharucoBoardMeshes: bad margin " + std::to_string(margin));
  const auto board = MakeBoard(spec);
  CharucoBoardMeshes out;
  const auto& first = board->objPoints.at(0);
  // Image rows of a marker run c0 -> c3 and columns c0 -> c1; right x down points away from the
  // viewer, so the front normal is minus their cross product.
  out.front_normal_B = -(ToEigen(first[1]) - ToEigen(first[0])).cross(ToEigen(first[3]) - ToEigen(first[0])).normalized();
  const Eigen::Vector3d n = out.front_normal_B;
  const Eigen::Vector3d lift = 1e-4 * n;
  const double sx = spec.squares_x * spec.square_length, sy = spec.squares_y * spec.square_length;
  out.centre_B = Eigen::Vector3d(sx / 2, sy / 2, 0);
  AddQuad({-margin, -margin, 0}, {sx + margin, -margin, 0}, {sx + margin, sy + margin, 0}, {-margin, sy + margin, 0}, n,
          &out.white);

  const int cells = board->dictionary->markerSize + 2;
  std::vector<Eigen::Vector2d> marker_centres;
  for (size_t m = 0; m < board->objPoints.size(); ++m) {
    const auto& c = board->objPoints[m];
    const Eigen::Vector3d c0 = ToEigen(c[0]), dx = (ToEigen(c[1]) - c0) / cells, dy = (ToEigen(c[3]) - c0) / cells;
    marker_centres.push_back(((ToEigen(c[0]) + ToEigen(c[2])) / 2).head<2>());
    cv::Mat bits;
    board->dictionary->drawMarker(board->ids[m], cells, bits, 1);
    for (int r = 0; r < cells; ++r) {
      for (int col = 0; col < cells;) {
        if (bits.at<std::uint8_t>(r, col) != 0) {
          ++col;
          continue;
        }
        int end = col;  // merge a run of black cells into one quad
        while (end < cells && bits.at<std::uint8_t>(r, end) == 0) ++end;
        const Eigen::Vector3d p = c0 + lift;
        AddQuad(p + col * dx + r * dy, p + end * dx + r * dy, p + end * dx + (r + 1) * dy, p + col * dx + (r + 1) * dy, n,
                &out.black);
        col = end;
      }
    }
  }
  // Black squares: those that hold no marker (markers sit in the white squares).
  for (int y = 0; y < spec.squares_y; ++y) {
    for (int x = 0; x < spec.squares_x; ++x) {
      const double x0 = x * spec.square_length, y0 = y * spec.square_length, s = spec.square_length;
      bool has_marker = false;
      for (const auto& mc : marker_centres) {
        has_marker = has_marker || (mc.x() > x0 && mc.x() < x0 + s && mc.y() > y0 && mc.y() < y0 + s);
      }
      if (has_marker) continue;
      AddQuad(Eigen::Vector3d(x0, y0, 0) + lift, Eigen::Vector3d(x0 + s, y0, 0) + lift,
              Eigen::Vector3d(x0 + s, y0 + s, 0) + lift, Eigen::Vector3d(x0, y0 + s, 0) + lift, n, &out.black);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> CharucoCornersInBoard(const CharucoBoardSpec& spec) {
  const auto board = MakeBoard(spec);
  std::vector<Eigen::Vector3d> corners;
  for (const auto& p : board->chessboardCorners) corners.push_back(ToEigen(p));
  return corners;
}

CharucoDetection DetectCharucoBoard(const ColorImage& image, const CharucoBoardSpec& spec, const CameraIntrinsics& K,
                                    int min_corners) {
  if (image.width() != K.width() || image.height() != K.height()) {
    throw std::invalid_argument("DetectCharucoBoard: the image is " + std::to_string(image.width()) + "x" +
                                std::to_string(image.height()) + " but the intrinsics are " + std::to_string(K.width()) +
                                "x" + std::to_string(K.height()));
  }
  const auto board = MakeBoard(spec);
  CharucoDetection result;
  const cv::Mat rgb(image.height(), image.width(), CV_8UC3, const_cast<std::uint8_t*>(image.data().data()));
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(gray, board->dictionary, marker_corners, marker_ids, params);
  result.markers = static_cast<int>(marker_ids.size());
  if (marker_ids.empty()) {
    result.reason = "no ArUco marker of the board found";
    return result;
  }
  cv::Mat camera = (cv::Mat_<double>(3, 3) << K.fx(), 0, K.cx(), 0, K.fy(), K.cy(), 0, 0, 1);
  cv::Mat dist = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, board, corners, ids, camera, dist);
  result.corners = static_cast<int>(ids.size());
  if (result.corners < min_corners) {
    result.reason = "only " + std::to_string(result.corners) + " ChArUco corners found, need " + std::to_string(min_corners);
    return result;
  }
  cv::Vec3d rvec, tvec;
  if (!cv::aruco::estimatePoseCharucoBoard(corners, ids, board, camera, dist, rvec, tvec)) {
    result.reason = "estimatePoseCharucoBoard failed (corners collinear?)";
    return result;
  }
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result.X_CB.linear()(r, c) = R.at<double>(r, c);
    result.X_CB.translation()(r) = tvec[r];
  }
  double sum = 0.0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d p_C = result.X_CB * ToEigen(board->chessboardCorners[ids[i]]);
    const Eigen::Vector2d uv(K.fx() * p_C.x() / p_C.z() + K.cx(), K.fy() * p_C.y() / p_C.z() + K.cy());
    sum += (uv - Eigen::Vector2d(corners[i].x, corners[i].y)).squaredNorm();
  }
  result.reprojection_rms_px = std::sqrt(sum / static_cast<double>(ids.size()));
  result.ok = true;
  return result;
}

}  // namespace tracepick::perception
