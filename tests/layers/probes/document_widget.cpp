// Read (not compiled) by layers_refuse_document_widget as if it were in ui/document: must be refused.
#include <QLabel>
