// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file i18n.h
/// Translations compiled into the binary (:/i18n/starcal_<lang>.qm): English and Simplified
/// Chinese. The language is chosen in Settings and kept in QSettings ("ui/language").
#include <QString>
#include <QStringList>

namespace starcal::gui {

/// "en", "zh_CN".
QStringList availableLanguages();
/// The saved choice, or the system language when it is available, else "en".
QString preferredLanguage();
void saveLanguage(const QString& lang);
/// Loads StarCal's and Qt's own translations for lang into the application (replacing earlier
/// ones). Returns false when StarCal's translation for lang is missing.
bool installLanguage(const QString& lang);

}  // namespace starcal::gui
