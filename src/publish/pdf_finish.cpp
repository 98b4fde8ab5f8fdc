// Finishing Cairo's PDF with qpdf: the print boxes, page labels, reading direction, date form
// and output intent Cairo 1.16 cannot write, and a deterministic /ID so the same book gives
// the same bytes.

// This code uses std::shared_ptr throughout, as qpdf 11 asks (qpdf/PointerHolder.hh).
#define POINTERHOLDER_TRANSITION 4
#include <cairo-pdf.h>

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
QPDFObjectHandle pageLabels(const Book& book, const std::vector<size_t>& pages) {
  QPDFObjectHandle numbers = QPDFObjectHandle::newArray();
  for (size_t i = 0; i < pages.size(); ++i) {
    const BookPage& page = book.pages[pages[i]];
    const BookPage* before = i > 0 ? &book.pages[pages[i - 1]] : nullptr;
    QPDFObjectHandle label = QPDFObjectHandle::newDictionary();
    if (page.kind == PageKind::kStory && page.number > 0) {
      const bool continues =
          before && before->kind == PageKind::kStory && before->number + 1 == page.number;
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

// What every PDF of a book gets: the dates in the D: form (Cairo 1.16 writes them without
// it), the output intent, and the bytes written with a deterministic /ID.
std::string finish(QPDF& pdf, const BookDate& date, const std::string& iccProfile) {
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
  QPDFWriter writer(pdf);
  writer.setOutputMemory();
  writer.setDeterministicID(true);
  writer.setStreamDataMode(qpdf_s_preserve);  // Cairo's streams are compressed already
  writer.write();
  auto buffer = writer.getBufferSharedPointer();
  return std::string(reinterpret_cast<const char*>(buffer->getBuffer()), buffer->getSize());
}

}  // namespace

void setPdfMetadata(cairo_surface_t* pdf, const Book& book, const PublishStyle& style,
                    const std::vector<std::string>& keywords, const BookDate& date) {
  const std::string title = book.title.empty() ? "A GameComic" : book.title;
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_AUTHOR, style.author.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_SUBJECT, style.subject.c_str());
  std::string words = style.keywords;
  for (const std::string& word : keywords) {
    if (!word.empty()) words += (words.empty() ? "" : ", ") + word;
  }
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_KEYWORDS, words.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "GameComic");
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, date.iso().c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_MOD_DATE, date.iso().c_str());
}

std::string finishPdf(const std::string& cairoPdf, const Book& book, const BookDate& date,
                      const std::string& iccProfile, const std::vector<size_t>& pages) {
  QPDF pdf;
  pdf.setSuppressWarnings(true);
  pdf.processMemoryFile("book.pdf", cairoPdf.data(), cairoPdf.size());
  const PageGeometry& g = book.geometry;
  const double top = g.bleed + g.slug;
  size_t index = 0;
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    const double left = g.trimLeft(index++);
    object.replaceKey("/TrimBox", box(left, top, left + g.width, top + g.height));
    object.replaceKey("/BleedBox",
                      box(g.slug, g.slug, g.mediaWidth() - g.slug, g.mediaHeight() - g.slug));
  }
  QPDFObjectHandle root = pdf.getRoot();
  root.replaceKey("/PageLabels", pageLabels(book, pages));
  root.replaceKey("/PageMode",
                  QPDFObjectHandle::newName(book.scenes.empty() ? "/UseNone" : "/UseOutlines"));
  if (g.rightToLeft) {
    QPDFObjectHandle preferences = QPDFObjectHandle::newDictionary();
    preferences.replaceKey("/Direction", QPDFObjectHandle::newName("/R2L"));
    root.replaceKey("/ViewerPreferences", preferences);
  }
  return finish(pdf, date, iccProfile);
}

std::string finishCoverPdf(const std::string& cairoPdf, const Book& book, double spine,
                           const BookDate& date, const std::string& iccProfile) {
  QPDF pdf;
  pdf.setSuppressWarnings(true);
  pdf.processMemoryFile("cover.pdf", cairoPdf.data(), cairoPdf.size());
  const PageGeometry& g = book.geometry;
  const double edge = g.bleed + g.slug;
  const double width = 2 * g.width + spine;
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    object.replaceKey("/TrimBox", box(edge, edge, edge + width, edge + g.height));
    object.replaceKey("/BleedBox",
                      box(g.slug, g.slug, edge + width + g.bleed, edge + g.height + g.bleed));
  }
  return finish(pdf, date, iccProfile);
}

}  // namespace gamecomic::publish
