#include "tfd/TransferFunction.h"
#include "tfd/TfFileFormat.h"
#include "tfd/TransferFunction1D.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace tfd {

namespace {

struct Registry {
    std::mutex mutex;
    QHash<QString, TransferFunction::Factory> factories;
    Registry() {
        factories.insert(TransferFunction1D::kindName(), [](const QJsonObject& json, QString* error) {
            return std::unique_ptr<TransferFunction>(TransferFunction1D::fromJson1D(json, error));
        });
    }
};

Registry& registry() {
    static Registry r;
    return r;
}

}  // namespace

TransferFunction::~TransferFunction() = default;

void TransferFunction::prepare(const PrepareContext&) const {}

void TransferFunction::registerKind(const QString& kind, Factory factory) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    r.factories[kind] = std::move(factory);  // QHash::insert copies; assignment moves
}

bool TransferFunction::isKindRegistered(const QString& kind) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    return r.factories.contains(kind);
}

std::unique_ptr<TransferFunction> TransferFunction::fromJson(const QJsonObject& json, QString* error) {
    const QString kind = json.value(QStringLiteral("kind")).toString();
    Factory factory;
    {
        auto& r = registry();
        std::lock_guard lock(r.mutex);
        factory = r.factories.value(kind);
    }
    if (!factory) {
        if (error) *error = tr("Unknown transfer function kind \"%1\".").arg(kind);
        return nullptr;
    }
    return factory(json, error);
}

void TransferFunction::unregisterKind(const QString& kind) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    if (kind != TransferFunction1D::kindName()) r.factories.remove(kind);
    TfFileFormat::removeKind(kind);  // its files' code is the plugin's too
}

QStringList TransferFunction::registeredKinds() {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    QStringList kinds = r.factories.keys();
    kinds.sort();
    return kinds;
}

std::unique_ptr<TransferFunction> TransferFunction::fromJsonKeepingUnknown(const QJsonObject& json, QString* error, QString* note) {
    const QString kind = json.value(QStringLiteral("kind")).toString();
    if (!kind.isEmpty() && !isKindRegistered(kind)) {
        if (note)
            *note = tr("The transfer function kind \"%1\" is provided by a plugin that is not loaded: it is kept unchanged "
                       "(and saved back as it is), but cannot be shown or edited.")
                        .arg(kind);
        return std::make_unique<UnknownTransferFunction>(json);
    }
    return fromJson(json, error);
}

std::unique_ptr<TransferFunction1D> TransferFunction::toOneDimensional(const ClassifyContext* context) const {
    if (!context) return nullptr;
    const Classification c = classification(*context);
    const Table1D* t = c.as<Table1D>();
    const bool holdable = t && !t->axis.derived && t->table.size() >= std::size_t(TransferFunction1D::kMinTableSize) &&
                          t->table.size() <= std::size_t(TransferFunction1D::kMaxTableSize);
    return holdable ? TransferFunction1D::fromTable(*t) : nullptr;
}

Classification TransferFunction::classification(const ClassifyContext& context) const {
    Classification c = classify(context);
    if (c.isDrawable()) {
        if (const QString why = c.validate(context.volume); !why.isEmpty())
            return Classification::refused(tr("Transfer function kind \"%1\": %2.").arg(kind(), why));
        return c;
    }
    return Classification::refused(tr("Transfer function kind \"%1\": %2").arg(kind(), c.refusal()));
}

QString UnknownTransferFunction::kind() const { return m_json.value(QStringLiteral("kind")).toString(); }

bool UnknownTransferFunction::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const UnknownTransferFunction*>(&other);
    return o && o->m_json == m_json;
}

Classification UnknownTransferFunction::classify(const ClassifyContext&) const {
    return Classification::refused(tr("no loaded plugin provides this kind, so it cannot be drawn (it is kept unchanged)."));
}

}  // namespace tfd
