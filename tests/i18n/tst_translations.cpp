// Fails when a .ts file has unfinished or vanished messages, or when the sources hold a string the .ts files
// lack: lupdate runs into a temporary copy and the result must equal the committed file's messages.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {
struct Messages {
    QSet<QString> keys; ///< context + source + comment
    QStringList unfinished;
    QStringList vanished;
    int plurals = 0;
};

Messages readTs(const QString& path)
{
    Messages m;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return m;
    QXmlStreamReader xml(&f);
    QString context, source, comment;
    bool inName = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto name = xml.name();
            if (name == u"name")
                context = xml.readElementText();
            else if (name == u"message") {
                source.clear();
                comment.clear();
                if (xml.attributes().value(QStringLiteral("numerus")) == u"yes")
                    ++m.plurals;
            } else if (name == u"source")
                source = xml.readElementText();
            else if (name == u"comment")
                comment = xml.readElementText();
            else if (name == u"translation") {
                const QString type = xml.attributes().value(QStringLiteral("type")).toString();
                const QString key = context + u'|' + source + u'|' + comment;
                if (type == u"unfinished")
                    m.unfinished << key;
                else if (type == u"vanished" || type == u"obsolete")
                    m.vanished << key;
                else
                    m.keys.insert(key);
                if (type == u"unfinished")
                    m.keys.insert(key);
            }
        }
    }
    Q_UNUSED(inName);
    return m;
}
} // namespace

class TestTranslations : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void complete_data();
    void complete();
    void inStepWithSources_data() { complete_data(); }
    void inStepWithSources();
};

void TestTranslations::complete_data()
{
    QTest::addColumn<QString>("language");
    QTest::addRow("Czech") << "cs";
    QTest::addRow("English") << "en";
}

void TestTranslations::complete()
{
    QFETCH(QString, language);
    const Messages m = readTs(QStringLiteral(ASCENT_SOURCE_DIR "/translations/ascent_%1.ts").arg(language));
    QVERIFY(m.keys.size() > 100);
    QVERIFY2(m.unfinished.isEmpty(), qPrintable(m.unfinished.mid(0, 5).join(u'\n')));
    QVERIFY2(m.vanished.isEmpty(), qPrintable(m.vanished.mid(0, 5).join(u'\n')));
    QVERIFY(m.plurals > 0);
}

void TestTranslations::inStepWithSources()
{
    QFETCH(QString, language);
    const QString committed = QStringLiteral(ASCENT_SOURCE_DIR "/translations/ascent_%1.ts").arg(language);
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("copy.ts"));
    QVERIFY(QFile::copy(committed, copy));
    // The same project description (sources, include paths) that CMake's update_translations uses.
    const QString project = dir.filePath(QStringLiteral("project.json"));
    QProcess generate;
    generate.start(QStringLiteral(ASCENT_CMAKE),
                   {QStringLiteral("-DIN_FILE=" ASCENT_LUPDATE_PROJECT_CMAKE),
                    QStringLiteral("-DOUT_FILE=") + project, QStringLiteral("-P"),
                    QStringLiteral(ASCENT_LUPDATE_PROJECT_SCRIPT)});
    QVERIFY(generate.waitForFinished(60000));
    QCOMPARE(generate.exitCode(), 0);
    QProcess lupdate;
    lupdate.setProcessChannelMode(QProcess::ForwardedChannels);
    lupdate.start(QStringLiteral(ASCENT_LUPDATE),
                  {QStringLiteral("-silent"), QStringLiteral("-locations"), QStringLiteral("none"),
                   QStringLiteral("-project"), project, QStringLiteral("-ts"), copy});
    QVERIFY(lupdate.waitForFinished(120000));
    QCOMPARE(lupdate.exitCode(), 0);
    const Messages before = readTs(committed);
    const Messages after = readTs(copy);
    QStringList added = QStringList(after.unfinished);
    QStringList removed = after.vanished;
    QVERIFY2(added.isEmpty(), qPrintable(QStringLiteral("strings missing from the .ts file:\n") +
                                         added.mid(0, 10).join(u'\n')));
    QVERIFY2(removed.isEmpty(), qPrintable(QStringLiteral("strings no longer in the sources:\n") +
                                           removed.mid(0, 10).join(u'\n')));
    QCOMPARE(after.keys.size(), before.keys.size());
}

QTEST_APPLESS_MAIN(TestTranslations)
#include "tst_translations.moc"
