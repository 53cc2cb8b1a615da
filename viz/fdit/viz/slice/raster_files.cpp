// The figures as PNG and PDF files: the part of the slice figure that needs Cairo, in a file
// of its own so that a build without Cairo (the web inspector) leaves it out.

#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/slice_row.h"

namespace fdit::viz {

void writeSlicePng(const SliceFrame& frame, const FigureOptions& options, const std::string& path,
                   double dpi) {
  const SliceFigure figure(frame, options);
  writePngFile(path, figure.page(), dpi, [&figure](Canvas& c) { figure.draw(c); });
}

void writeSlicePdf(const SliceFrame& frame, const FigureOptions& options, const std::string& path) {
  const SliceFigure figure(frame, options);
  writePdfFile(path, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
}

void writeSliceRowPng(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path, double dpi) {
  const SliceRow row(frames, options);
  writePngFile(path, row.page(), dpi, [&row](Canvas& c) { row.draw(c); });
}

void writeSliceRowPdf(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path) {
  const SliceRow row(frames, options);
  writePdfFile(path, row.page(), [&row](Canvas& c) { row.draw(c); });
}

}  // namespace fdit::viz
