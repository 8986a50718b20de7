#pragma once
// The abstract transfer function that the document, the history tree, sessions and renderers
// hold. A 1D TF over data values is one kind; the SOM designer adds a map-space kind. Nothing
// outside a kind's own code may assume which kind it holds.

#include "tfd/tfcore_export.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

#include <functional>
#include <memory>

namespace tfd {

class TFCORE_EXPORT TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::TransferFunction)

public:
    virtual ~TransferFunction();

    // A stable identifier of the kind, stored as "kind" in JSON ("tf1d", ...).
    virtual QString kind() const = 0;
    virtual std::unique_ptr<TransferFunction> clone() const = 0;
    // The full state, including "kind"; fromJson(toJson()) gives an equal TF.
    virtual QJsonObject toJson() const = 0;
    virtual bool equals(const TransferFunction& other) const = 0;

    using Factory = std::function<std::unique_ptr<TransferFunction>(const QJsonObject&, QString* error)>;
    // Kinds register a factory so sessions and the history tree can rebuild any TF. The 1D kind
    // is registered by the SDK itself; plugins register theirs in initialize().
    static void registerKind(const QString& kind, Factory factory);
    static bool isKindRegistered(const QString& kind);
    // Returns nullptr and sets *error (naming the problem) for unknown kinds or bad content.
    static std::unique_ptr<TransferFunction> fromJson(const QJsonObject& json, QString* error = nullptr);

protected:
    TransferFunction() = default;
    TransferFunction(const TransferFunction&) = default;
    TransferFunction& operator=(const TransferFunction&) = default;
};

}  // namespace tfd
