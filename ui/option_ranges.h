#pragma once
/// @file The window's spin boxes take their ranges from the option table, so that the window
/// accepts what the command line accepts.

#include "core/pipeline/option_table.h"

#include <QDoubleSpinBox>

namespace sp::ui {

/// Sets the range of `spin` to that of the option `name` (in the option's unit).
inline void setOptionRange(QDoubleSpinBox* spin, const char* name)
{
    if (const pipeline::OptionSpec* option = pipeline::findOption(name))
        spin->setRange(option->min, option->max);
}

} // namespace sp::ui
