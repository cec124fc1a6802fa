#include <ascent/document/language.hpp>

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <memory>

namespace ascent::ui {

namespace {
struct Installed {
    QString code;
    std::unique_ptr<QTranslator> own;
    std::unique_ptr<QTranslator> qt;
};
Installed& installed()
{
    static Installed i;
    return i;
}
} // namespace

QStringList Language::available()
{
    return {QStringLiteral("cs"), QStringLiteral("en")};
}

QString Language::systemDefault()
{
    const QString name = QLocale::system().name().left(2);
    return available().contains(name) ? name : QStringLiteral("en");
}

QString Language::environmentDefault()
{
    for (const char* variable : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        const QString value = qEnvironmentVariable(variable);
        if (value.isEmpty())
            continue;
        const QString code = value.left(2).toLower();
        return available().contains(code) ? code : QStringLiteral("en");
    }
    return QStringLiteral("en");
}

QString Language::current()
{
    return installed().code.isEmpty() ? QStringLiteral("en") : installed().code;
}

void Language::apply(const QString& requested)
{
    const QString code = available().contains(requested) ? requested : QStringLiteral("en");
    Installed& i = installed();
    if (i.own)
        QCoreApplication::removeTranslator(i.own.get());
    if (i.qt)
        QCoreApplication::removeTranslator(i.qt.get());
    i.own = std::make_unique<QTranslator>();
    i.qt = std::make_unique<QTranslator>();
    if (i.own->load(QStringLiteral(":/i18n/ascent_%1.qm").arg(code)))
        QCoreApplication::installTranslator(i.own.get());
    if (i.qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"),
                   QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(i.qt.get());
    i.code = code;
    QLocale::setDefault(code == u"cs" ? QLocale(QLocale::Czech, QLocale::CzechRepublic)
                                      : QLocale(QLocale::English, QLocale::UnitedKingdom));
}

} // namespace ascent::ui
