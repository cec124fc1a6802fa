// SPDX-License-Identifier: GPL-3.0-or-later
// render_icon: draws the application's SVG icon into square PNGs for the hicolor theme, at build time, so
// that the SVG stays the only source of the icon.
//   render_icon <icon.svg> <output dir> <size>...  writes <output dir>/<size>x<size>/apps/<icon>.png
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <QTextStream>

int main(int argc, char** argv)
{
    QCoreApplication application(argc, argv);
    const QStringList arguments = QCoreApplication::arguments();
    QTextStream err(stderr);
    if (arguments.size() < 4) {
        err << "usage: render_icon <icon.svg> <output dir> <size>...\n";
        return 2;
    }
    QSvgRenderer renderer(arguments.at(1));
    if (!renderer.isValid()) {
        err << "render_icon: " << arguments.at(1) << ": not a valid SVG file\n";
        return 1;
    }
    const QString name = QFileInfo(arguments.at(1)).completeBaseName();
    for (qsizetype i = 3; i < arguments.size(); ++i) {
        bool ok = false;
        const int size = arguments.at(i).toInt(&ok);
        if (!ok || size < 1 || size > 4096) {
            err << "render_icon: " << arguments.at(i) << ": not a size in pixels\n";
            return 2;
        }
        QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::transparent);
        {
            QPainter painter(&image);
            painter.setRenderHints(QPainter::Antialiasing | QPainter::SmoothPixmapTransform);
            renderer.render(&painter, QRectF(0, 0, size, size));
        }
        const QString folder = QStringLiteral("%1/%2x%2/apps").arg(arguments.at(2)).arg(size);
        const QString file = QStringLiteral("%1/%2.png").arg(folder, name);
        if (!QDir().mkpath(folder) || !image.convertToFormat(QImage::Format_ARGB32).save(file, "PNG")) {
            err << "render_icon: " << file << ": cannot be written\n";
            return 1;
        }
    }
    return 0;
}
