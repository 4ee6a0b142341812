// SPDX-License-Identifier: GPL-3.0-or-later
#include "i18n.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace starcal::gui {

QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("zh_CN")}; }

QString preferredLanguage() {
  const QString saved = QSettings().value(QStringLiteral("ui/language")).toString();
  if (availableLanguages().contains(saved)) return saved;
  return QLocale::system().name().startsWith(QLatin1String("zh")) ? QStringLiteral("zh_CN") : QStringLiteral("en");
}

void saveLanguage(const QString& lang) { QSettings().setValue(QStringLiteral("ui/language"), lang); }

bool installLanguage(const QString& lang) {
  static QTranslator* app = nullptr;
  static QTranslator* qt = nullptr;
  for (QTranslator** t : {&app, &qt}) {
    if (*t) {
      QCoreApplication::removeTranslator(*t);
      delete *t;
      *t = nullptr;
    }
  }
  app = new QTranslator;
  const bool ok = app->load(QStringLiteral(":/i18n/starcal_%1.qm").arg(lang));
  if (ok) QCoreApplication::installTranslator(app);
  qt = new QTranslator;
  if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt);
  QLocale::setDefault(QLocale(lang == QLatin1String("en") ? QStringLiteral("en_US") : lang));
  return ok;
}

}  // namespace starcal::gui
