#pragma once
// Preferences: the interface language (system, English, German, Simplified Chinese); applied at the
// next start, remembered in QSettings.
#include <QDialog>

class QComboBox;

namespace nss::gui {

class PreferencesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);
    void accept() override;

private:
    QComboBox* mLanguage;
};

} // namespace nss::gui
