#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

Document shared_document() {
    Document doc;
    auto shared = std::make_shared<EmitterDesc>(test::small_emitter());
    SceneEmitter a = make_instance("a", *shared);
    SceneEmitter b = make_instance("b", *shared);
    a.emitter = shared;
    b.emitter = shared;
    auto look = std::make_shared<render::RenderDesc>();
    doc.insert(a, look, 0);
    doc.insert(b, look, 1);
    doc.insert(make_instance("c", test::small_emitter(50.0f)), nullptr, 2);
    return doc;
}

TEST(Document, CopyIsDeepAndKeepsSharing) {
    const Document doc = shared_document();
    const Document copied = copy(doc);
    ASSERT_EQ(copied.size(), 3u);
    EXPECT_TRUE(same_content(doc, copied));
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NE(copied.file.scene.emitters[k].emitter, doc.file.scene.emitters[k].emitter) << k;
    }
    EXPECT_EQ(copied.file.scene.emitters[0].emitter, copied.file.scene.emitters[1].emitter);
    EXPECT_NE(copied.file.scene.emitters[0].emitter, copied.file.scene.emitters[2].emitter);
    EXPECT_EQ(copied.file.looks[0], copied.file.looks[1]);
    EXPECT_NE(copied.file.looks[0], doc.file.looks[0]);
    EXPECT_EQ(copied.file.looks[2], nullptr);
}

TEST(Document, SameContentComparesValues) {
    const Document doc = shared_document();
    Document other = copy(doc);
    other.file.scene.emitters[2].emitter->spawning.rate = 51.0f;
    EXPECT_FALSE(same_content(doc, other));
    other = copy(doc);
    other.file.looks[0]->size.scale = vec3(2.0f);
    EXPECT_FALSE(same_content(doc, other));
    other = copy(doc);
    other.file.scene.emitters[1].name = "renamed";
    EXPECT_FALSE(same_content(doc, other));
}

TEST(Document, UidsAreStableThroughInsertAndErase) {
    Document doc = shared_document();
    const InstanceUid b = doc.uids[1];
    const InstanceUid c = doc.uids[2];
    EXPECT_TRUE(doc.erase(doc.uids[0]));
    EXPECT_EQ(doc.index_of(b), 0u);
    EXPECT_EQ(doc.instance(c)->name, "c");
    const InstanceUid d = doc.insert(make_instance("d", EmitterDesc{}), nullptr, 0);
    EXPECT_NE(d, b);
    EXPECT_NE(d, c);
    EXPECT_EQ(doc.index_of(b), 1u);
    EXPECT_FALSE(doc.erase(12345));
    EXPECT_EQ(doc.instance(0), nullptr);
}

}  // namespace
}  // namespace mote::editor
