#include "window/preferences_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>

namespace nss::gui {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    mLanguage = new QComboBox;
    mLanguage->addItem(tr("System language"), QString());
    mLanguage->addItem(QStringLiteral("English"), QStringLiteral("en"));
    mLanguage->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
    mLanguage->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
    mLanguage->setCurrentIndex(std::max(0, mLanguage->findData(QSettings().value(QStringLiteral("language")).toString())));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Language"), mLanguage);
    form->addRow(new QLabel(tr("The language changes when Nullspace Studio starts again.")));
    form->addRow(buttons);
}

void PreferencesDialog::accept()
{
    QSettings().setValue(QStringLiteral("language"), mLanguage->currentData().toString());
    QDialog::accept();
}

} // namespace nss::gui
