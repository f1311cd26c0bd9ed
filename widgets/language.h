// The user interface language: English (the source texts) or a translation compiled from
// translations/activegaze_<code>.ts into the binary's resources. Switching installs the new
// QTranslator; every widget then gets QEvent::LanguageChange and retranslates itself.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTranslator>

#include <memory>

namespace ag {

class LanguageManager : public QObject {
  Q_OBJECT

 public:
  explicit LanguageManager(QObject* parent = nullptr);
  ~LanguageManager() override;

  // "en", "de", "ja", "sv".
  static QStringList Codes();
  // The language's own name ("Deutsch", "日本語", ...), not translated.
  static QString NativeName(const QString& code);
  // False (language unchanged) for an unknown code or a missing translation.
  bool SetLanguage(const QString& code);
  QString Language() const { return code_; }

 signals:
  void languageChanged(const QString& code);

 private:
  std::unique_ptr<QTranslator> translator_;
  QString code_ = "en";
};

}  // namespace ag
