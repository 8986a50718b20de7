#pragma once
/// \file
/// Translation for code outside classes. lupdate files a tr() call under the class or namespace
/// that encloses the call, so one file-level tr() helper serving functions in several scopes
/// (a class's members, free functions beside them) has its messages under several contexts.
/// translateFirst() looks them up in each context it is given, in order.

#include <QCoreApplication>
#include <QString>

#include <initializer_list>

namespace tfd {

inline QString translateFirst(std::initializer_list<const char*> contexts, const char* text, const char* disambiguation = nullptr, int n = -1) {
    QString untranslated = QString::fromUtf8(text);
    if (n >= 0) untranslated.replace(QLatin1String("%n"), QString::number(n));
    for (const char* context : contexts) {
        QString t = QCoreApplication::translate(context, text, disambiguation, n);
        if (t != untranslated) return t;
    }
    return untranslated;
}

}  // namespace tfd
