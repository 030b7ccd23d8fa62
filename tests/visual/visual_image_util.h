#pragma once
// PNG snapshots of ergon-visual read back, and the pixel counts the tests compare.

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace ergon::visual::test {

// The script's background (0.12 0.13 0.16) in 8-bit RGB.
constexpr double kBackground[3] = {0.12 * 255, 0.13 * 255, 0.16 * 255};
// Rows [pixel] from the bottom that hold the text, left out of the comparisons.
constexpr int kTextRows = 160;

// An RGB image read back.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // (dim 3 * width * height), bottom row first
  const unsigned char* at(int x, int y) const { return &rgb[3 * (y * width + x)]; }
};

inline Image readPng(const std::string& file) {
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  Image image;
  int dims[3];
  data->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  const int components = data->GetNumberOfScalarComponents();
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto* p = static_cast<unsigned char*>(data->GetScalarPointer(x, y, 0));
      for (int c = 0; c < 3; ++c)
        image.rgb.push_back(p[std::min(c, components - 1)]);
    }
  return image;
}

// Pixels above the text rows that are not the background.
inline int robotPixels(const Image& image) {
  int n = 0;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - kBackground[c]) > 12) {
          ++n;
          break;
        }
    }
  return n;
}

// Pixels of the tip trail's colour (RobotView's kTrailColour: 255, 217, 26, drawn unlit).
inline int trailPixels(const Image& image) {
  int n = 0;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      n += std::abs(p[0] - 255) <= 8 && std::abs(p[1] - 217) <= 8 && std::abs(p[2] - 26) <= 8;
    }
  return n;
}

// Pixels above the text rows that differ between two images of the same size.
inline int differentPixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = kTextRows; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(a.at(x, y)[c] - b.at(x, y)[c]) > 12) {
          ++n;
          break;
        }
  return n;
}

}  // namespace ergon::visual::test
