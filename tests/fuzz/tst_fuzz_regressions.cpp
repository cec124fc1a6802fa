// Every input the fuzzer ever found a problem with, kept and replayed through the same path.
#include "fuzz_one_input.hpp"

#include <QDir>
#include <QTest>

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void replay_data();
    void replay();
};

void TestFuzzRegressions::replay_data()
{
    QTest::addColumn<QString>("path");
    for (const QString& dir : {QStringLiteral(ASCENT_SOURCE_DIR "/tests/fuzz/regressions"),
                               QStringLiteral(ASCENT_SOURCE_DIR "/examples")})
        for (const QFileInfo& f : QDir(dir).entryInfoList(QDir::Files))
            QTest::addRow("%s", qPrintable(f.fileName())) << f.filePath();
}

void TestFuzzRegressions::replay()
{
    QFETCH(QString, path);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    ascent::fuzz::runOneInput(bytes.constData(), std::size_t(bytes.size())); // aborts on a finding
}

QTEST_APPLESS_MAIN(TestFuzzRegressions)
#include "tst_fuzz_regressions.moc"
