#include "widgets/language.h"

#include <QCoreApplication>

static void InitTranslationResources() { Q_INIT_RESOURCE(translations); }

namespace ag {

LanguageManager::LanguageManager(QObject* parent) : QObject(parent) {
  InitTranslationResources();
}

LanguageManager::~LanguageManager() {
  if (translator_) QCoreApplication::removeTranslator(translator_.get());
}

QStringList LanguageManager::Codes() { return {"en", "de", "ja", "sv"}; }

QString LanguageManager::NativeName(const QString& code) {
  if (code == "de") return QStringLiteral("Deutsch");
  if (code == "ja") return QString::fromUtf8("日本語");
  if (code == "sv") return QStringLiteral("Svenska");
  return QStringLiteral("English");
}

bool LanguageManager::SetLanguage(const QString& code) {
  if (!Codes().contains(code)) return false;
  std::unique_ptr<QTranslator> next;
  if (code != "en") {
    next = std::make_unique<QTranslator>();
    if (!next->load(QString(":/translations/activegaze_%1.qm").arg(code))) return false;
  }
  if (translator_) QCoreApplication::removeTranslator(translator_.get());
  translator_ = std::move(next);
  if (translator_) QCoreApplication::installTranslator(translator_.get());
  code_ = code;
  // Installing a translator sends LanguageChange; removing the last one (English) does too.
  emit languageChanged(code_);
  return true;
}

}  // namespace ag
