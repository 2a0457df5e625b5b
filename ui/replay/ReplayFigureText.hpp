#pragma once
// What the replay page writes for a figure: its name, its value as shown, the window it
// covers. Translated (tr contexts of their own); kept apart from the page so that the tests
// can format a summary's number exactly as the page shows it.
#include <QString>

#include "ui/replay/ReplayFigures.hpp"

namespace m3::ui {

/// "Cabin error X, rms" for "cabin_error_mm.x.rms"; the key itself for a key it does not know.
QString figureLabel(const ReplayFigure& figure);
/// Decimals shown for a figure's unit (0 for counts): the table shows the number rounded to
/// these, its full value in the cell's tooltip and Qt::UserRole.
int figureDecimals(const ReplayFigure& figure);
/// The value as the table shows it, or "unavailable".
QString figureValueText(const ReplayFigure& figure);
/// A number formatted as the table shows a figure of this kind.
QString figureNumberText(const ReplayFigure& figure, double value);
/// "tracking, 29.6–54.6 s" and the like.
QString figureWindowText(const ReplayFigure& figure);

}  // namespace m3::ui
