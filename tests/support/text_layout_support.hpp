#pragma once
// Where a rich-text page draws its glyphs: each line's glyph runs within that line.
#include <QAbstractTextDocumentLayout>
#include <QGlyphRun>
#include <QString>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>

/// Lays `page` out at `width` and returns the first line with a combining circumflex (the hat of m̂) whose
/// glyphs are drawn outside it, described; empty if none. `marks` counts the circumflexes seen.
inline QString hatDrawnOffItsLine(QTextDocument* page, double width, int& marks)
{
    page->setTextWidth(width);
    (void)page->documentLayout()->documentSize();
    marks = 0;
    for (QTextBlock b = page->begin(); b.isValid(); b = b.next()) {
        QTextLayout* layout = b.layout();
        for (int l = 0; l < layout->lineCount(); ++l) {
            const QTextLine line = layout->lineAt(l);
            const QString text = b.text().mid(line.textStart(), line.textLength());
            if (!text.contains(QChar(0x0302)))
                continue;
            marks += int(text.count(QChar(0x0302)));
            for (const QGlyphRun& run : layout->glyphRuns(line.textStart(), line.textLength())) {
                const QRectF drawn = run.boundingRect();
                if (drawn.top() < line.y() - 1.0 || drawn.bottom() > line.y() + line.height() + 1.0)
                    return QStringLiteral("%1: glyphs %2..%3, line %4..%5")
                        .arg(text)
                        .arg(drawn.top())
                        .arg(drawn.bottom())
                        .arg(line.y())
                        .arg(line.y() + line.height());
            }
        }
    }
    return {};
}
