// Finishing Cairo's PDF with qpdf: the print boxes, page labels and reading direction Cairo
// 1.16 cannot write, and a deterministic /ID so the same book gives the same bytes.

// This code uses std::shared_ptr throughout, as qpdf 11 asks (qpdf/PointerHolder.hh).
#define POINTERHOLDER_TRANSITION 4
#include <qpdf/Buffer.hh>
#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFPageObjectHelper.hh>
#include <qpdf/QPDFWriter.hh>
#include <stdexcept>

#include "publish/outputs.h"

namespace gamecomic::publish {
namespace {

QPDFObjectHandle box(double llx, double lly, double urx, double ury) {
  return QPDFObjectHandle::newArray(QPDFObjectHandle::Rectangle(llx, lly, urx, ury));
}

// /PageLabels: one range per run of story pages, a prefix-only label for other pages.
QPDFObjectHandle pageLabels(const Book& book) {
  QPDFObjectHandle numbers = QPDFObjectHandle::newArray();
  for (size_t i = 0; i < book.pages.size(); ++i) {
    const BookPage& page = book.pages[i];
    QPDFObjectHandle label = QPDFObjectHandle::newDictionary();
    if (page.kind == PageKind::kStory && page.number > 0) {
      const bool continues = i > 0 && book.pages[i - 1].kind == PageKind::kStory &&
                             book.pages[i - 1].number + 1 == page.number;
      if (continues) continue;
      label.replaceKey("/S", QPDFObjectHandle::newName("/D"));
      label.replaceKey("/St", QPDFObjectHandle::newInteger(page.number));
    } else {
      label.replaceKey("/P", QPDFObjectHandle::newUnicodeString(page.label));
    }
    numbers.appendItem(QPDFObjectHandle::newInteger(static_cast<long long>(i)));
    numbers.appendItem(label);
  }
  QPDFObjectHandle labels = QPDFObjectHandle::newDictionary();
  labels.replaceKey("/Nums", numbers);
  return labels;
}

}  // namespace

std::string finishPdf(const std::string& cairoPdf, const Book& book, const BookDate& date,
                      const std::string& iccProfile) {
  QPDF pdf;
  pdf.setSuppressWarnings(true);
  pdf.processMemoryFile("book.pdf", cairoPdf.data(), cairoPdf.size());
  const PageGeometry& g = book.geometry;
  const double trim = g.bleed + g.slug;
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    object.replaceKey("/TrimBox", box(trim, trim, trim + g.width, trim + g.height));
    object.replaceKey("/BleedBox",
                      box(g.slug, g.slug, g.mediaWidth() - g.slug, g.mediaHeight() - g.slug));
  }
  // Cairo 1.16 writes its dates without the D: of the PDF's date form.
  QPDFObjectHandle info = pdf.getTrailer().getKey("/Info");
  if (info.isDictionary()) {
    info.replaceKey("/CreationDate", QPDFObjectHandle::newString(date.pdf()));
    info.replaceKey("/ModDate", QPDFObjectHandle::newString(date.pdf()));
  }
  QPDFObjectHandle root = pdf.getRoot();
  if (!iccProfile.empty()) {
    // What the colours mean, for a print shop: sRGB.
    QPDFObjectHandle profile = QPDFObjectHandle::newStream(&pdf, iccProfile);
    profile.getDict().replaceKey("/N", QPDFObjectHandle::newInteger(3));
    QPDFObjectHandle intent = QPDFObjectHandle::newDictionary();
    intent.replaceKey("/Type", QPDFObjectHandle::newName("/OutputIntent"));
    intent.replaceKey("/S", QPDFObjectHandle::newName("/GTS_PDFX"));
    intent.replaceKey("/OutputConditionIdentifier",
                      QPDFObjectHandle::newString("sRGB IEC61966-2.1"));
    intent.replaceKey("/Info", QPDFObjectHandle::newString("sRGB IEC61966-2.1"));
    intent.replaceKey("/RegistryName", QPDFObjectHandle::newString("http://www.color.org"));
    intent.replaceKey("/DestOutputProfile", profile);
    QPDFObjectHandle intents = QPDFObjectHandle::newArray();
    intents.appendItem(pdf.makeIndirectObject(intent));
    root.replaceKey("/OutputIntents", intents);
  }
  root.replaceKey("/PageLabels", pageLabels(book));
  root.replaceKey("/PageMode",
                  QPDFObjectHandle::newName(book.scenes.empty() ? "/UseNone" : "/UseOutlines"));
  if (g.rightToLeft) {
    QPDFObjectHandle preferences = QPDFObjectHandle::newDictionary();
    preferences.replaceKey("/Direction", QPDFObjectHandle::newName("/R2L"));
    root.replaceKey("/ViewerPreferences", preferences);
  }
  QPDFWriter writer(pdf);
  writer.setOutputMemory();
  writer.setDeterministicID(true);
  writer.setStreamDataMode(qpdf_s_preserve);  // Cairo's streams are compressed already
  writer.write();
  auto buffer = writer.getBufferSharedPointer();
  return std::string(reinterpret_cast<const char*>(buffer->getBuffer()), buffer->getSize());
}

}  // namespace gamecomic::publish
